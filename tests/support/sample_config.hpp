// The shipped sample config (examples/hopper.json) with top-level keys added or replaced, as
// text: how the tests of optional config objects (`ride`, `outputs`, ...) build their inputs.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/files.hpp"

namespace fr9dof::test {

inline const std::filesystem::path kSampleJson =
    std::filesystem::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper.json";

/// examples/hopper.json without its "$schema", each key of `extra` added or replaced.
inline std::string sample_with(const nlohmann::ordered_json& extra) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_text(kSampleJson));
    j.erase("$schema");
    for (const auto& item : extra.items()) j[item.key()] = item.value();
    return j.dump(1);
}

}  // namespace fr9dof::test
