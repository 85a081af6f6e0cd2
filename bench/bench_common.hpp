// Shared constants of the fr9dof benchmarks: the FLOP count per frequency point and the
// peak assumed for this machine. docs/performance.md derives and discusses them.
#pragma once

namespace fr9dof::bench {

// ---- FLOP count per frequency point (real FP64 operations; docs/performance.md) ---------
// Conventions: complex add 2, complex multiply 6, complex multiply-add 8, complex divide 11,
// real x complex multiply-add 4. Transcendentals (4 sin/cos pairs of the delays) and the
// pivot search are not counted. Useful work only: what an ideal implementation must do.
inline constexpr double kFlopsZ = 3 * 81 + 1;          // Z = K - w^2 M + j w C: 244
inline constexpr double kFlopsLu = 204 * 8 + 36 * 11;  // 9x9 LU: sum m^2 madds, sum m divs: 2028
inline constexpr double kFlopsSolve = (36 + 36) * 8 + 9 * 11;  // L then U, one RHS: 675
inline constexpr double kFlopsRhs = (2 * 72 * 4 + 9 * 4) + (2 * 36 * 4 + 9 * 4);  // b_a, b_c: 936
/// Z + LU + 2 solves + both right-hand sides: the solve kernel.
inline constexpr double kFlopsKernel = kFlopsZ + kFlopsLu + 2 * kFlopsSolve + kFlopsRhs;  // 4558
/// 15 response quantities per input (3 complex products per axle force, centerplate, DOFs).
inline constexpr double kFlopsResponse = 2 * (4 * (3 * 6 + 2 * 2) + 16);  // 208
/// PSDs |q|^2 S for 15 quantities x 2 inputs, and the trapezoid sums for 32 columns.
inline constexpr double kFlopsPsdRms = 2 * 15 * 4 + 32 * 4;  // 248
/// A full frequency point of analyse_speed (without the rcond estimate, which is extra work).
inline constexpr double kFlopsPoint = kFlopsKernel + kFlopsResponse + kFlopsPsdRms;  // 5014

// ---- Peak of this machine (AMD EPYC, family 0x1A = Zen 5, 2 vCPUs at 2.096 GHz) ----------
/// Clock assumed [GHz]: the TSC / nominal frequency /proc/cpuinfo reports; boost unknown in the VM.
inline constexpr double kClockGhz = 2.096;
/// FP64 FLOP per cycle per core with AVX-512 FMA: 2 FMA pipes x 8 doubles x 2.
inline constexpr double kFlopsPerCycleAvx512 = 32;
/// FP64 FLOP per cycle per core with the baseline x86-64 ISA (SSE2, no FMA) the default
/// build targets: 2 multiply + 2 add pipes x 2 doubles.
inline constexpr double kFlopsPerCycleSse2 = 8;
inline constexpr double kPeakAvx512 = kClockGhz * 1e9 * kFlopsPerCycleAvx512;  // 67.1 GFLOP/s
inline constexpr double kPeakSse2 = kClockGhz * 1e9 * kFlopsPerCycleSse2;      // 16.8 GFLOP/s

}  // namespace fr9dof::bench
