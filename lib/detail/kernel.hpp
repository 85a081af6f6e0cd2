/// @file detail/kernel.hpp
/// @brief Test and benchmark switches of the transfer solve kernel: private to the library
///        (not installed; tests/ and bench/ include it by relative path to compare the
///        instruction-set versions, against the static library).
#pragma once

#include <string>
#include <vector>

namespace fr9dof::detail {

/// @brief The instruction-set versions of the solve kernel this CPU can run, best first:
/// "x86-64-v4" (AVX-512), "x86-64-v3" (AVX2, FMA), "x86-64" (SSE2); "portable" on other
/// targets or with FR9DOF_MULTIVERSION=OFF.
std::vector<std::string> transfer_kernel_versions();

/// @brief Selects a version by name ("auto": the best) for all solvers of the process.
/// Results of versions agree to rounding, not bit for bit (FMA).
/// @return false (and nothing changes) when the name is unknown or the CPU cannot run it.
bool select_transfer_kernel(const std::string& name);

}  // namespace fr9dof::detail
