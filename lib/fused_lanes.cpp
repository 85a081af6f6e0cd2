// The fused lane case's post step (lib/detail/fused_lanes.hpp): the response quantities,
// |q|^2 S and the trapezoid rows in the SIMD lanes, after the transfer kernel's solve.
// Compiled with -ffp-contract=off (CMakeLists.txt): every expression below is
// ResponseEvaluator::evaluate's (lib/response.cpp) or psd_row's (lib/analysis.cpp) with the
// same operations in the same order, so each lane gives the scalar code's bits.
#include "detail/fused_lanes.hpp"

namespace fr9dof::detail {

namespace {

/// The quantities of one input in lanes, |q|^2 s per column, and the rows added in lane order.
template <int W>
FR9DOF_INLINE void post_input(const ResponseLanes& r, const typename Lanes<W>::LaneVec& x,
                              typename Lanes<W>::V w, typename Lanes<W>::V s, bool alignment,
                              const FusedBlock& b, PsdSums& sums) {
    using V = typename Lanes<W>::V;
    V qr[kQuantities], qi[kQuantities];
    for (int i = 0; i < kDofs; ++i) {
        qr[i] = x.re[i];
        qi[i] = x.im[i];
    }
    const V T64 = -w * w;
    // phi_C - w^2 x_C / g
    const V body_r = x.re[8] + T64 * x.re[6] / r.g;
    const V body_i = x.im[8] + T64 * x.im[6] / r.g;
    qr[kCenterplatePosition] = r.t65 * T64 * x.re[8] - r.h2 * body_r;  // FR(1)
    qi[kCenterplatePosition] = r.t65 * T64 * x.im[8] - r.h2 * body_i;
    qr[kCenterplateForce] = r.wc * body_r;  // FR(2)
    qi[kCenterplateForce] = r.wc * body_i;
    for (int ax = 0; ax < kAxles; ++ax) {
        const int k = ax < 2 ? 0 : 3;
        const ResponseLanes::Axle& a = r.axle[std::size_t(ax)];
        const V b_x = a.bx_per_w * w, b_t = a.bt_per_w * w, b_w = a.bw_per_w * w;
        const double stat = alignment ? a.static_alignment : a.static_crosslevel;
        const V x1r = x.re[k], x1i = x.im[k], x2r = x.re[k + 1], x2i = x.im[k + 1],
                x3r = x.re[k + 2], x3i = x.im[k + 2];
        V fr, fi;
        if (r.complex_product) {
            fr = a.a_x * x1r - b_x * x1i + a.a_t * x2r - b_t * x2i + a.a_w * x3r - b_w * x3i + stat;
            fi = a.a_x * x1i + b_x * x1r + a.a_t * x2i + b_t * x2r + a.a_w * x3i + b_w * x3r;
        } else {
            fr = b_x * x1i + a.a_x * x1r + b_t * x2i + a.a_t * x2r + b_w * x3i + a.a_w * x3r + stat;
            fi = b_x * x1r + a.a_x * x1i + b_t * x2r + a.a_t * x2i + b_w * x3r + a.a_w * x3i + stat;
        }
        qr[kAxleForce0 + ax] = fr;
        qi[kAxleForce0 + ax] = fi;
    }
    V p[kQuantities];
    for (int q = 0; q < kQuantities; ++q) p[q] = (qr[q] * qr[q] + qi[q] * qi[q]) * s;  // abs2 * s
    for (int l = 0; l < b.count; ++l) {
        if (b.skip[l]) continue;
        PsdSums::Row row;
        for (int q = 0; q < kQuantities; ++q) row[std::size_t(q)] = p[q][l];
        row[kTrackInputColumn] = s[l];
        sums.add(b.f_hz[l], row);
    }
}

template <int W>
FR9DOF_INLINE void fused_post(const ResponseLanes& r, const typename Lanes<W>::LaneVec& xa,
                              const typename Lanes<W>::LaneVec& xc, const FusedBlock& b,
                              PsdSums& alignment, PsdSums& crosslevel) {
    using V = typename Lanes<W>::V;
    V w = {}, sa = {}, sc = {};
    for (int l = 0; l < W; ++l) {
        const int k = l < b.count ? l : b.count - 1;  // the kernel's lanes repeat the last point
        w[l] = b.w[k];
        sa[l] = b.s_alignment[k];
        sc[l] = b.s_crosslevel[k];
    }
    post_input<W>(r, xa, w, sa, true, b, alignment);
    post_input<W>(r, xc, w, sc, false, b, crosslevel);
}

}  // namespace

FR9DOF_FLATTEN void fused_post_portable(const ResponseLanes& r, const Lanes<2>::LaneVec& xa,
                                        const Lanes<2>::LaneVec& xc, const FusedBlock& b,
                                        PsdSums& alignment, PsdSums& crosslevel) {
    fused_post<2>(r, xa, xc, b, alignment, crosslevel);
}
#if FR9DOF_HAVE_KERNEL_VERSIONS
__attribute__((target("arch=x86-64-v3"))) FR9DOF_FLATTEN void fused_post_v3(
    const ResponseLanes& r, const Lanes<4>::LaneVec& xa, const Lanes<4>::LaneVec& xc,
    const FusedBlock& b, PsdSums& alignment, PsdSums& crosslevel) {
    fused_post<4>(r, xa, xc, b, alignment, crosslevel);
}
__attribute__((target("arch=x86-64-v4"))) FR9DOF_FLATTEN void fused_post_v4(
    const ResponseLanes& r, const Lanes<8>::LaneVec& xa, const Lanes<8>::LaneVec& xc,
    const FusedBlock& b, PsdSums& alignment, PsdSums& crosslevel) {
    fused_post<8>(r, xa, xc, b, alignment, crosslevel);
}
#endif

}  // namespace fr9dof::detail
