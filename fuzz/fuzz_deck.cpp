// libFuzzer target: the FR9DOF deck reader (lib/io/input/deck_reader.cpp) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fr9dof::fuzz::run_one([&] {
        return fr9dof::io::load_study_from_string(
            text, "fuzz.deck", fr9dof::io::InputKind::deck);
    });
    return 0;
}
