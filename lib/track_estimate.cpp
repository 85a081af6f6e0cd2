// Welch's PSD estimate, the log-space fit of eqs. (15)-(16), profile synthesis by FFT
// (include/fr9dof/track_estimate.hpp, docs/model.md section 15).
#include "fr9dof/track_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>

#include "detail/text.hpp"
#include "fr9dof/error.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof {

namespace {

using cplx = std::complex<double>;

bool power_of_two(std::size_t n) { return n >= 1 && (n & (n - 1)) == 0; }

/// In-place radix-2 FFT, X_k = sum_n x_n e^{-2 pi i k n / N}.
void fft(std::vector<cplx>& a) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double ang = -(2 * kPi) / double(len);
        for (std::size_t i = 0; i < n; i += len)
            for (std::size_t k = 0; k < len / 2; ++k) {
                const cplx w = std::polar(1.0, ang * double(k));
                const cplx u = a[i + k], v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
            }
    }
}

std::vector<double> hann(std::size_t L) {
    std::vector<double> w(L);
    for (std::size_t n = 0; n < L; ++n) w[n] = 0.5 - 0.5 * std::cos(2 * kPi * double(n) / double(L));
    return w;
}

/// psi(x) and psi'(x) for x > 0 (recurrence to x >= 8, then the asymptotic series).
double digamma(double x) {
    double r = 0;
    for (; x < 8; x += 1) r -= 1 / x;
    const double f = 1 / (x * x);
    return r + std::log(x) - 0.5 / x - f * (1.0 / 12 - f * (1.0 / 120 - f * (1.0 / 252)));
}
double trigamma(double x) {
    double r = 0;
    for (; x < 8; x += 1) r += 1 / (x * x);
    const double f = 1 / (x * x);
    return r + 1 / x + f / 2 + f / x * (1.0 / 6 - f * (1.0 / 30 - f / 42));
}

/// ln S = c + g(W, ln theta): fits c (closed form) and ln theta (a grid, then golden
/// section), with the standard errors of fit_alignment.
SpectrumFit fit_one(const PsdEstimate& e, double omega_min, double omega_max,
                    double (*g)(double omega, double ln_theta, double fixed), double fixed,
                    const char* what) {
    std::vector<double> w, ly;
    for (std::size_t k = 0; k < e.omega.size(); ++k)
        if (e.omega[k] >= omega_min && e.omega[k] <= omega_max && e.psd[k] > 0) {
            w.push_back(e.omega[k]);
            ly.push_back(std::log(e.psd[k]));
        }
    if (w.size() < 3)
        throw InvalidParameter({{what, double(w.size()),
                                 "needs at least 3 estimate ordinates in the fit band [" +
                                     detail::number_text(omega_min) + ", " +
                                     detail::number_text(omega_max) + "] rad/m"}});
    const double n = double(w.size());
    auto offset = [&](double lt) {
        double s = 0;
        for (std::size_t i = 0; i < w.size(); ++i) s += ly[i] - g(w[i], lt, fixed);
        return s / n;
    };
    auto cost = [&](double lt) {
        const double c = offset(lt);
        double s = 0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            const double r = ly[i] - c - g(w[i], lt, fixed);
            s += r * r;
        }
        return s;
    };
    const double lo = std::log(omega_min) - 4, hi = std::log(omega_max) + 4;
    double best = lo, best_cost = cost(lo);
    const int grid = 400;
    for (int i = 1; i <= grid; ++i) {
        const double lt = lo + (hi - lo) * i / grid;
        const double c = cost(lt);
        if (c < best_cost) best = lt, best_cost = c;
    }
    double a = best - (hi - lo) / grid, b = best + (hi - lo) / grid;
    const double gr = 0.5 * (std::sqrt(5.0) - 1);
    double x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1 = cost(x1), f2 = cost(x2);
    for (int it = 0; it < 100 && b - a > 1e-12; ++it) {
        if (f1 < f2) {
            b = x2, x2 = x1, f2 = f1, x1 = b - gr * (b - a), f1 = cost(x1);
        } else {
            a = x1, x1 = x2, f1 = f2, x2 = a + gr * (b - a), f2 = cost(x2);
        }
    }
    const double lt = 0.5 * (a + b);
    const double nu = 2 / (e.relative_error * e.relative_error);
    const double bias = digamma(nu / 2) - std::log(nu / 2);  // E ln S_hat - ln S
    SpectrumFit f;
    f.points = w.size();
    f.constant = std::exp(offset(lt) - bias);
    f.rolloff = std::exp(lt);
    f.rms_log_residual = std::sqrt(cost(lt) / n);
    // Covariance of (ln constant, ln theta): var(ln S_hat) (J^T J)^-1, J = [1, dg/dln theta].
    double s11 = n, s12 = 0, s22 = 0;
    for (double wi : w) {
        const double h = 1e-5;
        const double d = (g(wi, lt + h, fixed) - g(wi, lt - h, fixed)) / (2 * h);
        s12 += d, s22 += d * d;
    }
    const double det = s11 * s22 - s12 * s12;
    const double var = trigamma(nu / 2) * e.neighbour_inflation * e.neighbour_inflation;
    f.constant_rel_error = det > 0 ? std::sqrt(var * s22 / det) : NAN;
    f.rolloff_rel_error = det > 0 ? std::sqrt(var * s11 / det) : NAN;
    return f;
}

/// ln of eq. (15) without ln AX: -2 ln W - ln(1 + W^2 / OMGC^2).
double g_alignment(double w, double ln_oc, double) {
    return -2 * std::log(w) - std::log1p(w * w * std::exp(-2 * ln_oc));
}
/// ln of eq. (16) without ln APHI, OMGC fixed: 2 ln OMGC - ln(W^2 + OMGC^2) - ln(W^2 + OMGS^2).
double g_crosslevel(double w, double ln_os, double oc) {
    return 2 * std::log(oc) - std::log(w * w + oc * oc) - std::log(w * w + std::exp(2 * ln_os));
}

}  // namespace

std::vector<ParameterProblem> WelchOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (segment_length != 0 && (!power_of_two(segment_length) || segment_length < 16))
        problems.push_back({"segment_length", double(segment_length), "must be a power of 2 >= 16"});
    if (!(overlap >= 0 && overlap < 1))
        problems.push_back({"overlap", overlap, "must be in [0, 1)"});
    return problems;
}

PsdEstimate welch_psd(const std::vector<double>& y, double ds, const WelchOptions& opt) {
    const std::size_t n = y.size();
    std::size_t L = opt.segment_length;
    if (L == 0) {
        L = 16;
        while (L * 2 * 8 <= n) L *= 2;
    }
    std::vector<ParameterProblem> problems;
    if (!(std::isfinite(ds) && ds > 0)) problems.push_back({"step", ds, "must be > 0 [m]"});
    for (auto& p : opt.problems()) problems.push_back(std::move(p));
    if (problems.empty() && n < L)
        problems.push_back({"samples", double(n),
                            "the record is shorter than one segment of " +
                                detail::number_text(L) + " samples"});
    if (!problems.empty()) throw InvalidParameter(std::move(problems));

    const std::vector<double> w = hann(L);
    double sw2 = 0;
    for (double x : w) sw2 += x * x;
    const std::size_t shift = std::max<std::size_t>(1, L - std::size_t(std::lround(opt.overlap * double(L))));
    PsdEstimate e;
    e.segment_length = L;
    for (std::size_t k = 1; k < L / 2; ++k) e.omega.push_back(2 * kPi * double(k) / (double(L) * ds));
    e.psd.assign(e.omega.size(), 0.0);
    std::vector<cplx> buf(L);
    // Linear detrend: the least-squares line over n = 0 .. L-1.
    const double nm = 0.5 * double(L - 1);
    double snn = 0;
    for (std::size_t i = 0; i < L; ++i) snn += (double(i) - nm) * (double(i) - nm);
    for (std::size_t start = 0; start + L <= n; start += shift) {
        double mean = 0, sxy = 0;
        for (std::size_t i = 0; i < L; ++i) mean += y[start + i];
        mean /= double(L);
        for (std::size_t i = 0; i < L; ++i) sxy += (double(i) - nm) * (y[start + i] - mean);
        const double slope = sxy / snn;
        for (std::size_t i = 0; i < L; ++i)
            buf[i] = w[i] * (y[start + i] - mean - slope * (double(i) - nm));
        fft(buf);
        for (std::size_t k = 1; k < L / 2; ++k) e.psd[k - 1] += std::norm(buf[k]);
        ++e.segments;
    }
    const double scale = 2 * ds / sw2 / (2 * kPi) / double(e.segments);  // one-sided, per rad/m
    for (double& p : e.psd) p *= scale;
    // Welch's variance of the average of K overlapping segments.
    const double K = double(e.segments);
    double sum = 0;
    for (std::size_t m = 1; m < e.segments && m * shift < L; ++m) {
        double c = 0;
        for (std::size_t i = 0; i + m * shift < L; ++i) c += w[i] * w[i + m * shift];
        sum += (1 - double(m) / K) * (c * c) / (sw2 * sw2);
    }
    e.relative_error = std::sqrt((1 + 2 * sum) / K);
    double r = 0;
    for (int j = 1; j <= 3; ++j) {
        cplx c = 0;
        for (std::size_t i = 0; i < L; ++i)
            c += w[i] * w[i] * std::polar(1.0, 2 * kPi * j * double(i) / double(L));
        r += std::norm(c) / (sw2 * sw2);
    }
    e.neighbour_inflation = std::sqrt(1 + 2 * r);
    return e;
}

SpectrumFit fit_alignment(const PsdEstimate& e, double omega_min, double omega_max) {
    return fit_one(e, omega_min, omega_max, &g_alignment, 0.0, "alignment fit");
}

SpectrumFit fit_crosslevel(const PsdEstimate& e, double oc, double omega_min, double omega_max,
                           double oc_error) {
    if (!(std::isfinite(oc) && oc > 0))
        throw InvalidParameter({{"rolloff_frequency", oc, "must be > 0 [rad/m]"}});
    SpectrumFit f = fit_one(e, omega_min, omega_max, &g_crosslevel, oc, "crosslevel fit");
    if (oc_error > 0) {
        const double h = 0.01;
        const SpectrumFit up = fit_one(e, omega_min, omega_max, &g_crosslevel, oc * std::exp(h), "");
        const SpectrumFit dn = fit_one(e, omega_min, omega_max, &g_crosslevel, oc * std::exp(-h), "");
        const double dc = (std::log(up.constant) - std::log(dn.constant)) / (2 * h);
        const double dr = (std::log(up.rolloff) - std::log(dn.rolloff)) / (2 * h);
        f.constant_rel_error = std::hypot(f.constant_rel_error, dc * oc_error);
        f.rolloff_rel_error = std::hypot(f.rolloff_rel_error, dr * oc_error);
    }
    return f;
}

std::vector<ParameterProblem> SampledProfileOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (!(std::isfinite(step) && step > 0)) problems.push_back({"step", step, "must be > 0 [m]"});
    if (!power_of_two(samples) || samples < 16)
        problems.push_back({"samples", double(samples), "must be a power of 2 >= 16"});
    if (!(omega_min > 0 && omega_max > omega_min))
        problems.push_back({"band", omega_min, "needs 0 < omega_min < omega_max [rad/m]"});
    return problems;
}

std::vector<double> synthesize_sampled_profile(double (*spatial_psd)(const TrackSpectra&, double),
                                               const TrackSpectra& spectra,
                                               const SampledProfileOptions& options) {
    if (auto problems = options.problems(); !problems.empty())
        throw InvalidParameter(std::move(problems));
    const double ds = options.step, omega_min = options.omega_min, omega_max = options.omega_max;
    const std::size_t N = options.samples;
    const std::uint64_t seed = options.seed;
    const double dW = 2 * kPi / (double(N) * ds);
    std::vector<cplx> z(N, 0.0);
    std::mt19937_64 rng(seed);
    std::size_t used = 0;
    for (std::size_t k = 1; k < N / 2; ++k) {
        const double phase = 2 * kPi * double(rng() >> 11) * 0x1.0p-53;  // drawn for every k
        const double W = double(k) * dW;
        if (W < omega_min || W > omega_max) continue;
        const double s = spatial_psd(spectra, W);
        if (!(s >= 0))
            throw InvalidParameter({{"spectrum", W, "is undefined at this spatial frequency "
                                                    "[rad/m] (outside a table with an error tail)"}});
        z[k] = std::polar(std::sqrt(2 * s * dW), -phase);
        ++used;
    }
    if (used == 0)
        throw InvalidParameter({{"band", omega_min,
                                 "holds no grid frequency k 2 pi / (N ds) below the Nyquist "
                                 "frequency"}});
    fft(z);  // sum_k a_k e^{-i phi_k} e^{-i W_k s_n}: its real part is the sum of cosines
    std::vector<double> y(N);
    for (std::size_t n = 0; n < N; ++n) y[n] = z[n].real();
    return y;
}

}  // namespace fr9dof
