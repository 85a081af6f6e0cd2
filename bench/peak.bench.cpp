// The clock and the FP64 peak of this machine, measured instead of assumed (issue 22;
// docs/performance.md "Conditions"):
//   BM_clock_integer_chain  a chain of dependent 64-bit integer adds (1 cycle each on every
//                           x86-64 core of the last 15 years): adds per second = the clock
//                           the core runs at (boost included), counter "GHz".
//   BM_peak_fma_avx512      12 independent chains of 512-bit FMAs (8 doubles, 2 FLOP each),
//   BM_peak_fma_avx2        and of 256-bit ones: FLOP per second per core, counter "GFLOPs";
//   BM_peak_sse2            mul + add pairs on 128-bit registers (the baseline ISA, no FMA).
// The kernels run for the CPU only if it has the instructions (skipped otherwise).
#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

void BM_clock_integer_chain(benchmark::State& state) {
    constexpr std::int64_t kAdds = 1 << 20;
    for (auto _ : state) {
        std::int64_t x = 0;
        for (std::int64_t i = 0; i < kAdds / 16; ++i) {
            // 16 dependent adds per iteration; the loop counter runs alongside.
            asm volatile(
                "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
                : "+r"(x));
        }
        benchmark::DoNotOptimize(x);
    }
    state.counters["GHz"] = benchmark::Counter(double(kAdds) * double(state.iterations()) / 1e9,
                                               benchmark::Counter::kIsRate);
}
BENCHMARK(BM_clock_integer_chain);

template <int Bytes>
struct Vec {
    typedef double V __attribute__((vector_size(Bytes)));
};

template <int Bytes, bool Fma>
inline __attribute__((always_inline)) void chains(benchmark::State& state) {
    using V = typename Vec<Bytes>::V;
    constexpr int kChains = 12;
    constexpr int kSteps = 4096;
    constexpr int kLanes = Bytes / 8;
    V acc[kChains];
    const V a = V{} + 0.999999, b = V{} + 1e-7;
    for (int c = 0; c < kChains; ++c) acc[c] = V{} + double(c);
    for (auto _ : state) {
        for (int s = 0; s < kSteps; ++s)
            for (int c = 0; c < kChains; ++c) {
                acc[c] = acc[c] * a + b;  // contracted to one FMA where the ISA has it
                if constexpr (Bytes == 64) asm volatile("" : "+v"(acc[c]));
                else asm volatile("" : "+x"(acc[c]));
            }
    }
    benchmark::DoNotOptimize(acc);
    state.counters["GFLOPs"] =
        benchmark::Counter(2.0 * kLanes * kChains * kSteps * double(state.iterations()) / 1e9,
                           benchmark::Counter::kIsRate);
    (void)Fma;
}

__attribute__((target("avx512f,fma"))) void BM_peak_fma_avx512(benchmark::State& state) {
    if (!__builtin_cpu_supports("avx512f")) {
        state.SkipWithError("no AVX-512");
        for (auto _ : state) {}
        return;
    }
    chains<64, true>(state);
}
BENCHMARK(BM_peak_fma_avx512);

__attribute__((target("avx2,fma"))) void BM_peak_fma_avx2(benchmark::State& state) {
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        state.SkipWithError("no AVX2/FMA");
        for (auto _ : state) {}
        return;
    }
    chains<32, true>(state);
}
BENCHMARK(BM_peak_fma_avx2);

void BM_peak_sse2(benchmark::State& state) { chains<16, false>(state); }
BENCHMARK(BM_peak_sse2);

}  // namespace
