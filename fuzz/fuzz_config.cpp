// libFuzzer target: the JSON config loader (lib/io/input/config_reader.cpp, json_reader.cpp) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fr9dof::fuzz::run_one([&] {
        return fr9dof::io::load_study_from_string(
            text, "fuzz.json", fr9dof::io::InputKind::json);
    });
    return 0;
}
