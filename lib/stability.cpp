// Eigenvalues, modes and critical speed of the 9-DOF model (include/fr9dof/stability.hpp,
// docs/stability.md).
//
// GCC 12 reports a false "may be used uninitialized" warning inside Eigen 3.4's
// triangular matrix-vector product (instantiated by EigenSolver) at -O2; it is not about
// this file's code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "fr9dof/stability.hpp"


#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>

#include "fr9dof/error.hpp"
#include "fr9dof/transfer.hpp"
#include "fr9dof/units.hpp"
#include "detail/eigen_view.hpp"
#include "detail/text.hpp"

namespace fr9dof {

namespace {


using detail::as_eigen;
using detail::to_fixed;

// The Eigen types of the computations (the public types are plain: fr9dof/matrix.hpp).
using EMatrix9 = Eigen::Matrix<double, kDofs, kDofs>;
using EVector9 = Eigen::Matrix<double, kDofs, 1>;
using EVector9c = Eigen::Matrix<std::complex<double>, kDofs, 1>;
using EMatrix18 = Eigen::Matrix<double, kStates, kStates>;
using EVector18c = Eigen::Matrix<std::complex<double>, kStates, 1>;
using Matrix18c = Eigen::Matrix<std::complex<double>, kStates, kStates>;
using Vector18 = Eigen::Matrix<double, kStates, 1>;

EMatrix18 state_matrix_eigen(const VehicleModel& model);  // state_matrix() in Eigen

// DOF indices (0-based) in FR9DOF's order.
constexpr int kFrontLateral = 0, kFrontYaw = 1, kFrontWarp = 2;
constexpr int kRearLateral = 3;
constexpr int kBodyLateral = 6, kBodyYaw = 7, kBodyRoll = 8;

constexpr bool is_lateral(int dof) {
    return dof == kFrontLateral || dof == kRearLateral || dof == kBodyLateral;
}

// --- eigenvalue problem -----------------------------------------------------------------

/// Diagonal similarity D (powers of 2) with D^-1 A D balanced in the sense of LAPACK's
/// dgebal (row and column 1-norms of similar size; Parlett & Reinsch 1969). It makes the
/// eigenvalues of A, whose blocks have very different scales, accurate to near machine
/// precision relative to each eigenvalue's own scale. A is overwritten by D^-1 A D.
Vector18 balance(EMatrix18& a) {
    constexpr double radix = 2.0;
    constexpr double radix2 = radix * radix;
    Vector18 scale = Vector18::Ones();
    for (int sweep = 0; sweep < 100; ++sweep) {
        bool done = true;
        for (int i = 0; i < kStates; ++i) {
            double c = 0.0;
            double r = 0.0;
            for (int j = 0; j < kStates; ++j) {
                if (j == i) continue;
                c += std::abs(a(j, i));
                r += std::abs(a(i, j));
            }
            if (c == 0.0 || r == 0.0) continue;
            const double s = c + r;
            double f = 1.0;
            double g = r / radix;
            while (c < g) {
                f *= radix;
                c *= radix2;
            }
            g = r * radix;
            while (c > g) {
                f /= radix;
                c /= radix2;
            }
            if ((c + r) / f < 0.95 * s) {
                done = false;
                scale(i) *= f;
                a.row(i) /= f;
                a.col(i) *= f;
            }
        }
        if (done) break;
    }
    return scale;
}

struct EigenDecomposition {
    EVector18c values;
    Matrix18c vectors;  // columns: eigenvectors of A (not normalised)
};

EigenDecomposition decompose(const VehicleModel& model, bool with_vectors) {
    EMatrix18 a = state_matrix_eigen(model);
    const Vector18 scale = balance(a);
    Eigen::EigenSolver<EMatrix18> solver(a, with_vectors);
    FR9DOF_CHECK(
        solver.info() == Eigen::Success,
        "eigenvalues of the state matrix did not converge at V = " +
            detail::number_text(model.speed) + " m/s (" +
            detail::number_text(model.speed / us::foot_m) + " ft/s)");
    EigenDecomposition d;
    d.values = solver.eigenvalues();
    if (with_vectors) d.vectors = scale.asDiagonal() * solver.eigenvectors();
    return d;
}

// --- mode shapes and names ----------------------------------------------------------------

double phase_deg(std::complex<double> z) { return std::arg(z) * 180.0 / kPi; }

/// Phase of b relative to a, in (-180, 180] [deg].
double relative_phase_deg(std::complex<double> a, std::complex<double> b) {
    return phase_deg(b * std::conj(a));
}

/// Modal kinetic energy per body, from the physical shape and the symmetric part of M.
BodyShares body_shares(const Matrix9& mass, const EVector9c& physical) {
    const EMatrix9 m_sym = 0.5 * (as_eigen(mass) + as_eigen(mass).transpose());
    const EVector9c mv = m_sym.cast<std::complex<double>>() * physical;
    std::array<double, 3> e{};
    for (int i = 0; i < kDofs; ++i) {
        e[static_cast<std::size_t>(i / 3)] +=
            std::max(0.0, (std::conj(physical(i)) * mv(i)).real());
    }
    const double total = e[0] + e[1] + e[2];
    if (!(total > 0.0)) return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
    return {e[0] / total, e[1] / total, e[2] / total};
}

/// "lateral/yaw/warp"-style list of the kinds whose amplitude is at least `threshold`
/// of the largest of the three.
std::string kinds(const std::array<double, 3>& amplitude, const std::array<const char*, 3>& name,
                  double threshold) {
    const double top = std::max({amplitude[0], amplitude[1], amplitude[2]});
    std::string text;
    for (std::size_t k = 0; k < 3; ++k) {
        if (top > 0.0 && amplitude[k] >= threshold * top) {
            if (!text.empty()) text += '/';
            text += name[k];
        }
    }
    return text;
}

/// Share of a body's kinetic energy that makes it worth naming in a description [-].
constexpr double kNamedBodyShare = 0.2;
/// Kinds within a body at or above this fraction of the body's largest are named [-].
constexpr double kNamedKind = 0.3;

/// The trucks' part of a mode: which truck(s) move, and per kind (lateral, yaw, warp) the
/// component of the moving truck (the larger of the two when both move).
struct TruckView {
    bool front_only = false;
    bool rear_only = false;
    std::array<double, 3> amplitude{};
    std::array<std::complex<double>, 3> component{};
};

TruckView truck_view(const Mode& m) {
    TruckView t;
    const double front = m.energy.front_truck;
    const double rear = m.energy.rear_truck;
    const double ratio = front / std::max(front + rear, 1e-300);
    t.front_only = ratio >= 0.8;
    t.rear_only = ratio <= 0.2;
    for (std::size_t k = 0; k < 3; ++k) {
        const std::complex<double> f = m.shape(static_cast<int>(k));
        const std::complex<double> r = m.shape(static_cast<int>(3 + k));
        t.component[k] = t.front_only ? f : t.rear_only ? r : (std::abs(f) >= std::abs(r) ? f : r);
        t.amplitude[k] = std::abs(t.component[k]);
    }
    return t;
}

/// Kinematic (wheelset-steered) truck motion: an oscillatory mode whose trucks have a
/// scaled component of at least 0.5 of the largest, whose truck lateral and
/// yaw are both present, with yaw about +-90 deg from lateral (psi = x'/V for rolling
/// without slip), at a frequency between 0.7 times the rigid truck's and 1.3 times the
/// free wheelset's kinematic frequency (the warp stiffness puts a real truck in between).
bool is_kinematic(const Mode& m, const TruckView& t, const VehicleParams& p, double speed) {
    const double top = std::max({t.amplitude[0], t.amplitude[1], t.amplitude[2]});
    // The trucks must move as much as anything else (the shape's largest entry is 1).
    if (!m.oscillatory || top < 0.5) return false;
    if (t.amplitude[0] < 0.1 * top || t.amplitude[1] < 0.1 * top) return false;
    const double d = std::abs(relative_phase_deg(t.component[0], t.component[1]));
    if (std::abs(d - 90.0) > 30.0) return false;
    return m.damped_frequency_hz >= 0.7 * truck_kinematic_frequency_hz(p, speed) &&
           m.damped_frequency_hz <= 1.3 * wheelset_kinematic_frequency_hz(p, speed);
}

/// "front truck lateral/yaw", "front and rear trucks warp in phase", ...
std::string truck_text(const Mode& m, const TruckView& t, bool kinematic) {
    std::string text = t.front_only  ? "front truck "
                       : t.rear_only ? "rear truck "
                                     : "front and rear trucks ";
    if (kinematic) {
        // Lateral and yaw are what make the motion kinematic: always named.
        const double top = std::max({t.amplitude[0], t.amplitude[1], t.amplitude[2]});
        text += t.amplitude[2] >= kNamedKind * top ? "lateral/yaw/warp" : "lateral/yaw";
    } else {
        text += kinds(t.amplitude, {"lateral", "yaw", "warp"}, kNamedKind);
    }
    if (!t.front_only && !t.rear_only) {
        // Phase between the trucks in their largest kind.
        const auto k = static_cast<int>(std::max_element(t.amplitude.begin(), t.amplitude.end()) -
                                        t.amplitude.begin());
        const double d = relative_phase_deg(m.shape(k), m.shape(3 + k));
        text += std::abs(d) < 90.0 ? " in phase" : " in anti-phase";
    }
    if (kinematic) text += ", kinematic";
    return text;
}

std::string body_kinds(const Vector9c& v) {
    const std::array<double, 3> amp{std::abs(v(kBodyLateral)), std::abs(v(kBodyYaw)),
                                    std::abs(v(kBodyRoll))};
    std::string text = kinds(amp, {"lateral", "yaw", "roll"}, kNamedKind);
    const double top = std::max({amp[0], amp[1], amp[2]});
    if (amp[0] >= kNamedKind * top && amp[2] >= kNamedKind * top) {
        // Lateral displacement at height z above the CG: x_C - z phi_C (roll positive
        // clockwise seen from the rear). Roll centre z = Re(x_C / phi_C): above the CG is
        // the lower sway (the lower part swings most), below it the upper sway.
        const double z = (v(kBodyLateral) / v(kBodyRoll)).real();
        text += z > 0.0 ? " (lower sway)" : " (upper sway)";
    }
    return text;
}

/// Names a mode (docs/stability.md section 3) and sets m.kinematic:
///  1. a kinematic truck mode is named after the trucks, whatever the car body's share
///     (the body follows the trucks quasi-statically but carries most kinetic energy);
///  2. otherwise after the body with the larger modal kinetic energy (car body >= 1/2, or
///     the trucks), adding the other body when its share is >= kNamedBodyShare;
///  3. real modes end in ", non-oscillatory" (decaying) or ", divergent" (growing).
std::string describe(Mode& m, const VehicleParams& p, double speed) {
    const TruckView trucks = truck_view(m);
    m.kinematic = is_kinematic(m, trucks, p, speed);
    const double truck_share = m.energy.front_truck + m.energy.rear_truck;
    std::string text;
    if (!m.kinematic && m.energy.car_body >= 0.5) {
        text = "car body " + body_kinds(m.shape);
        if (truck_share >= kNamedBodyShare) text += ", with " + truck_text(m, trucks, false);
    } else {
        text = truck_text(m, trucks, m.kinematic);
        if (m.energy.car_body >= kNamedBodyShare) text += ", with car body " + body_kinds(m.shape);
    }
    if (!m.oscillatory) text += m.stable ? ", non-oscillatory" : ", divergent";
    return text;
}

Mode make_mode(const VehicleModel& model, std::complex<double> s, const EVector9c& physical_raw) {
    Mode m;
    m.eigenvalue = s;
    m.oscillatory = s.imag() > 0.0;
    const double abs_s = std::abs(s);
    m.natural_frequency_hz = abs_s / (2.0 * kPi);
    m.damped_frequency_hz = std::abs(s.imag()) / (2.0 * kPi);
    m.damping_ratio = abs_s > 0.0 ? -s.real() / abs_s : 0.0;
    m.stable = s.real() < 0.0;
    m.length_scale = mode_length_scale(model.params);

    EVector9c scaled = physical_raw;
    for (int i = 0; i < kDofs; ++i)
        if (is_lateral(i)) scaled(i) /= m.length_scale;
    Eigen::Index top = 0;
    scaled.cwiseAbs().maxCoeff(&top);
    if (std::abs(scaled(top)) > 0.0) scaled /= scaled(top);
    scaled(top) = 1.0;  // exactly 1, phase 0
    m.shape = to_fixed(scaled);

    EVector9c physical = scaled;
    for (int i = 0; i < kDofs; ++i)
        if (is_lateral(i)) physical(i) *= m.length_scale;
    m.energy = body_shares(model.mass, physical);

    for (int i = 0; i < kDofs; ++i) {
        const double a = std::abs(scaled(i));
        if (a >= kDominantComponent)
            m.dominant.push_back({i, a, i == top ? 0.0 : phase_deg(scaled(i))});
    }
    std::stable_sort(
        m.dominant.begin(), m.dominant.end(),
        [](const ModeComponent& x, const ModeComponent& y) { return x.amplitude > y.amplitude; });
    m.description = describe(m, model.params, model.speed);
    return m;
}

// --- tracking ------------------------------------------------------------------------------

/// Optimal assignment (Hungarian algorithm, O(n^2 m)) for a cost matrix with
/// rows <= cols; returns for each row its column.
std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) {
    const int n = static_cast<int>(cost.size());
    if (n == 0) return {};
    const int m = static_cast<int>(cost[0].size());
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(static_cast<std::size_t>(n + 1)), v(static_cast<std::size_t>(m + 1));
    std::vector<int> p(static_cast<std::size_t>(m + 1)), way(static_cast<std::size_t>(m + 1));
    for (int i = 1; i <= n; ++i) {
        p[0] = i;
        int j0 = 0;
        std::vector<double> minv(static_cast<std::size_t>(m + 1), inf);
        std::vector<char> used(static_cast<std::size_t>(m + 1), 0);
        do {
            used[static_cast<std::size_t>(j0)] = 1;
            const int i0 = p[static_cast<std::size_t>(j0)];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= m; ++j) {
                const auto uj = static_cast<std::size_t>(j);
                if (used[uj]) continue;
                const double cur = cost[static_cast<std::size_t>(i0 - 1)][uj - 1] -
                                   u[static_cast<std::size_t>(i0)] - v[uj];
                if (cur < minv[uj]) {
                    minv[uj] = cur;
                    way[uj] = j0;
                }
                if (minv[uj] < delta) {
                    delta = minv[uj];
                    j1 = j;
                }
            }
            for (int j = 0; j <= m; ++j) {
                const auto uj = static_cast<std::size_t>(j);
                if (used[uj]) {
                    u[static_cast<std::size_t>(p[uj])] += delta;
                    v[uj] -= delta;
                } else {
                    minv[uj] -= delta;
                }
            }
            j0 = j1;
        } while (p[static_cast<std::size_t>(j0)] != 0);
        do {
            const int j1 = way[static_cast<std::size_t>(j0)];
            p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> row_to_col(static_cast<std::size_t>(n), -1);
    for (int j = 1; j <= m; ++j)
        if (p[static_cast<std::size_t>(j)] != 0)
            row_to_col[static_cast<std::size_t>(p[static_cast<std::size_t>(j)] - 1)] = j - 1;
    return row_to_col;
}

constexpr double kEigenvalueWeight = 0.1;  // weight of the eigenvalue distance in the cost
constexpr double kRefineMac = 0.9;         // halve a step when a matched MAC is below this
constexpr int kMaxRefinement = 6;          // at most 2^6 sub-steps per coarse step
constexpr double kRejectMac = 0.3;         // a match below this ends the locus

struct Assignment {
    std::vector<int> next_of_prev;  // for each mode at the previous speed: index at the next, or -1
    double worst_mac = 1.0;         // over accepted matches
};

Assignment assign(const std::vector<Mode>& prev, const std::vector<Mode>& next) {
    const std::size_t n = prev.size();
    const std::size_t m = next.size();
    std::vector<std::vector<double>> mac(n, std::vector<double>(m));
    std::vector<std::vector<double>> cost(n, std::vector<double>(m));
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
            mac[i][j] = modal_assurance(prev[i].shape, next[j].shape);
            const std::complex<double> a = prev[i].eigenvalue;
            const std::complex<double> b = next[j].eigenvalue;
            const double denom = std::abs(a) + std::abs(b);
            const double distance = denom > 0.0 ? std::abs(a - b) / denom : 0.0;
            cost[i][j] = 1.0 - mac[i][j] + kEigenvalueWeight * distance;
        }
    }
    Assignment result;
    result.next_of_prev.assign(n, -1);
    if (n == 0 || m == 0) return result;
    std::vector<int> match;
    if (n <= m) {
        match = hungarian(cost);
    } else {
        std::vector<std::vector<double>> transposed(m, std::vector<double>(n));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < m; ++j) transposed[j][i] = cost[i][j];
        const std::vector<int> prev_of_next = hungarian(transposed);
        match.assign(n, -1);
        for (std::size_t j = 0; j < m; ++j)
            if (prev_of_next[j] >= 0)
                match[static_cast<std::size_t>(prev_of_next[j])] = static_cast<int>(j);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const int j = match[i];
        if (j < 0) continue;
        const double q = mac[i][static_cast<std::size_t>(j)];
        if (q < kRejectMac) continue;
        result.next_of_prev[i] = j;
        result.worst_mac = std::min(result.worst_mac, q);
    }
    return result;
}

struct Sample {
    double speed = 0;
    std::vector<Mode> modes;
    std::vector<int> locus_of_mode;  // filled by the tracker
};

double max_real_part(const std::vector<Mode>& ms) {
    double r = -std::numeric_limits<double>::infinity();
    for (const Mode& m : ms) r = std::max(r, m.eigenvalue.real());
    return r;
}

bool any_unstable(const std::vector<Mode>& ms) { return max_real_part(ms) >= 0.0; }

class Tracker {
public:
    Tracker(const VehicleParams& params, const ModelOptions& options)
        : params_(params), options_(options) {}

    Sample evaluate(double speed) {
        ++evaluations_;
        Sample s;
        s.speed = speed;
        s.modes = modes(build_model(params_, speed, options_));
        return s;
    }

    void start(Sample first) {
        first.locus_of_mode.resize(first.modes.size());
        for (std::size_t j = 0; j < first.modes.size(); ++j) first.locus_of_mode[j] = new_locus();
        samples_.push_back(std::move(first));
    }

    /// Advances from the last sample to `next`, halving the step while the MAC is poor.
    void advance(Sample next, int depth = 0) {
        const Sample& prev = samples_.back();
        Assignment a = assign(prev.modes, next.modes);
        if (a.worst_mac < kRefineMac && depth < kMaxRefinement) {
            Sample mid = evaluate(0.5 * (prev.speed + next.speed));
            advance(std::move(mid), depth + 1);
            advance(std::move(next), depth + 1);
            return;
        }
        min_mac_ = std::min(min_mac_, a.worst_mac);
        next.locus_of_mode.assign(next.modes.size(), -1);
        for (std::size_t i = 0; i < a.next_of_prev.size(); ++i) {
            const int j = a.next_of_prev[i];
            if (j >= 0) next.locus_of_mode[static_cast<std::size_t>(j)] = prev.locus_of_mode[i];
        }
        for (int& l : next.locus_of_mode)
            if (l < 0) l = new_locus();
        samples_.push_back(std::move(next));
    }

    const std::vector<Sample>& samples() const { return samples_; }
    int loci() const { return loci_; }
    int evaluations() const { return evaluations_; }
    double min_mac() const { return min_mac_; }

private:
    int new_locus() { return loci_++; }

    const VehicleParams& params_;
    const ModelOptions& options_;
    std::vector<Sample> samples_;
    int loci_ = 0;
    int evaluations_ = 0;
    double min_mac_ = 1.0;
};

}  // namespace

// ---------------------------------------------------------------------------------------------

namespace {
EMatrix18 state_matrix_eigen(const VehicleModel& model) {
    // Symmetric diagonal scaling S = diag(1/sqrt|M_ii|) so that the condition estimate does
    // not depend on the mix of units (kg, kg m^2): M^-1 = S (S M S)^-1 S.
    EVector9 s = EVector9::Ones();
    for (int i = 0; i < kDofs; ++i) {
        const double d = std::abs(model.mass(i, i));
        if (d > 0.0 && std::isfinite(d)) s(i) = 1.0 / std::sqrt(d);
    }
    const EMatrix9 scaled = s.asDiagonal() * as_eigen(model.mass) * s.asDiagonal();
    // Reciprocal 2-norm condition number from the singular values (Eigen's LU rcond()
    // estimate does not see an exactly zero pivot).
    const EVector9 sigma = Eigen::JacobiSVD<EMatrix9>(scaled).singularValues();
    const double rcond = sigma(0) > 0.0 ? sigma(kDofs - 1) / sigma(0) : 0.0;
    if (!(rcond >= kSingularRcond)) {
        throw SingularSystem(std::numeric_limits<double>::infinity(),
                             std::isfinite(rcond) ? rcond : 0.0);
    }
    const Eigen::PartialPivLU<EMatrix9> lu(scaled);
    EMatrix18 a = EMatrix18::Zero();
    a.topRightCorner<kDofs, kDofs>().setIdentity();
    // FR9DOF eq. 17 without inputs: x'' = -M^-1 K x - M^-1 C x'.
    a.bottomLeftCorner<kDofs, kDofs>() =
        -(s.asDiagonal() * lu.solve(s.asDiagonal() * as_eigen(model.stiffness)));
    a.bottomRightCorner<kDofs, kDofs>() =
        -(s.asDiagonal() * lu.solve(s.asDiagonal() * as_eigen(model.damping)));
    return a;
}
}  // namespace

Matrix18 state_matrix(const VehicleModel& model) { return to_fixed(state_matrix_eigen(model)); }

Vector18c eigenvalues(const VehicleModel& model) {
    return to_fixed(decompose(model, false).values);
}

double mode_length_scale(const VehicleParams& params) noexcept { return params.semi_gauge; }

namespace {
double mean_conicity(const VehicleParams& p) {
    double sum = 0.0;
    for (const AxleContact& a : p.axles) sum += a.conicity;
    return sum / kAxles;
}
}  // namespace

double wheelset_kinematic_frequency_hz(const VehicleParams& params, double speed) noexcept {
    const double lambda = mean_conicity(params);
    if (!(lambda > 0.0)) return 0.0;
    return speed / (2.0 * kPi) * std::sqrt(lambda / (params.semi_gauge * params.wheel_radius));
}

double truck_kinematic_frequency_hz(const VehicleParams& params, double speed) noexcept {
    const double ratio = params.semi_wheelbase / params.semi_gauge;
    return wheelset_kinematic_frequency_hz(params, speed) / std::sqrt(1.0 + ratio * ratio);
}

double modal_assurance(const Vector9c& a, const Vector9c& b) noexcept {
    const double na = as_eigen(a).squaredNorm();
    const double nb = as_eigen(b).squaredNorm();
    if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
    return std::min(1.0, std::norm(as_eigen(a).dot(as_eigen(b))) / (na * nb));  // dot() conjugates a
}

std::vector<Mode> modes(const VehicleModel& model) {
    const EigenDecomposition d = decompose(model, true);
    std::vector<Mode> result;
    result.reserve(kStates);
    for (int k = 0; k < kStates; ++k) {
        const std::complex<double> s = d.values(k);
        if (s.imag() < 0.0) continue;  // the conjugate of a pair already kept
        const EVector9c dof_part = d.vectors.col(k).head<kDofs>();
        result.push_back(make_mode(model, s, dof_part));
    }
    std::stable_sort(result.begin(), result.end(), [](const Mode& a, const Mode& b) {
        return a.natural_frequency_hz < b.natural_frequency_hz;
    });
    return result;
}

StabilityFlag stability_flag(const VehicleModel& model, double tolerance) {
    FR9DOF_CHECK(tolerance >= 0.0 && std::isfinite(tolerance),
                 "stability tolerance must be finite and >= 0, not " +
                     detail::number_text(tolerance));
    StabilityFlag flag;
    flag.checked = true;
    // Eigenvalues first: a mode is flagged by its eigenvalue alone (make_mode's damping
    // ratio -Re(s)/|s|), so the eigenvectors (half the cost) are computed only where one
    // is flagged, for the modes' descriptions. Eigen's Schur form does not depend on
    // whether the vectors are wanted, so the eigenvalues are bit for bit those of modes().
    {
        const EVector18c values = decompose(model, false).values;
        double max_real = -std::numeric_limits<double>::infinity();
        bool flagged = false;
        for (int k = 0; k < kStates; ++k) {
            const std::complex<double> s = values(k);
            if (s.imag() < 0.0) continue;  // as modes(): the conjugate of a pair already kept
            const double abs_s = std::abs(s);
            const double damping_ratio = abs_s > 0.0 ? -s.real() / abs_s : 0.0;
            max_real = std::max(max_real, s.real());
            flagged = flagged || damping_ratio <= tolerance || s.real() >= 0.0;
        }
        if (!flagged) {
            flag.max_real_part = max_real;
            flag.stable = true;
            return flag;
        }
    }
    const std::vector<Mode> ms = modes(model);
    flag.max_real_part = max_real_part(ms);
    flag.stable = true;
    for (const Mode& m : ms) {
        if (m.damping_ratio <= tolerance || m.eigenvalue.real() >= 0.0) {
            flag.stable = false;
            char numbers[96];
            std::snprintf(numbers, sizeof numbers, ": %.4g Hz, damping ratio %.4g",
                          m.oscillatory ? m.damped_frequency_hz : m.natural_frequency_hz,
                          m.damping_ratio);
            flag.unstable_modes.push_back(m.description + numbers);
        }
    }
    return flag;
}

std::string_view to_string(CriticalSpeedStatus status) noexcept {
    switch (status) {
        case CriticalSpeedStatus::found:
            return "found";
        case CriticalSpeedStatus::none_in_range:
            return "none_in_range";
        case CriticalSpeedStatus::unstable_at_start:
            return "unstable_at_start";
    }
    return "unknown";
}

namespace {
constexpr double kCriticalSpeedRelativeFloor = 1e-9;  ///< bracket floor: 1e-9 x the speed

/// The least damping ratio of a sample's modes [-] (NaN ratios, of a zero eigenvalue, are
/// left out: any_unstable() already counts Re s >= 0).
double least_damping(const std::vector<Mode>& ms) {
    double z = std::numeric_limits<double>::infinity();
    for (const Mode& m : ms)
        if (!std::isnan(m.damping_ratio)) z = std::min(z, m.damping_ratio);
    return z;
}

/// The coarse scan and its refinement (docs/stability.md section 5).
class Scan {
public:
    Scan(Tracker& tracker, const CriticalSpeedProgress& progress, double v_from, double v_to)
        : tracker_(tracker), progress_(progress), v_from_(v_from), v_to_(v_to) {}

    /// Advances the tracker to `next`, first halving [last sample, next] in log speed
    /// while both ends are stable and the least damping ratio at its ends could reach zero
    /// inside it: zeta(a) + zeta(b) < kScanDampingSlope * ln(b / a).
    void to(Sample next, int depth = 0) {
        const Sample& prev = tracker_.samples().back();
        if (!unstable_seen_ && depth < kMaxScanRefinement && refinements_ < budget_ &&
            !any_unstable(prev.modes) && !any_unstable(next.modes)) {
            const double h = std::log(next.speed / prev.speed);
            const double z = least_damping(prev.modes) + least_damping(next.modes);
            const double v_mid = std::sqrt(prev.speed * next.speed);
            if (z < kScanDampingSlope * h && v_mid > prev.speed && v_mid < next.speed) {
                ++refinements_;
                Sample mid = tracker_.evaluate(v_mid);
                to(std::move(mid), depth + 1);
                to(std::move(next), depth + 1);
                return;
            }
        }
        if (any_unstable(next.modes)) unstable_seen_ = true;
        const double v = next.speed;
        tracker_.advance(std::move(next));
        if (progress_) progress_(v, v_from_, v_to_, tracker_.evaluations());
    }

    void set_budget(int budget) { budget_ = budget; }

private:
    Tracker& tracker_;
    const CriticalSpeedProgress& progress_;
    double v_from_, v_to_;
    bool unstable_seen_ = false;
    int refinements_ = 0;
    int budget_ = 0;
};
}  // namespace

int critical_speed_scan_steps(double v_from, double v_to, int coarse_steps) {
    if (!(v_from > 0.0 && v_to > v_from && std::isfinite(v_to))) return coarse_steps;
    const double decades = std::log10(v_to / v_from);
    const double by_decade = std::ceil(kScanStepsPerDecade * decades - 1e-9);
    return std::max(coarse_steps, static_cast<int>(std::min(by_decade, 1e6)));
}

std::vector<ParameterProblem> CriticalSpeedOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (!(std::isfinite(tolerance_m_per_s) && tolerance_m_per_s > 0.0))
        problems.push_back(
            {"critical_speed.tolerance", tolerance_m_per_s, "must be finite and > 0 [m/s]"});
    if (coarse_steps < 1 || coarse_steps > 100000)
        problems.push_back({"critical_speed.coarse_steps", static_cast<double>(coarse_steps),
                            "must be in 1 .. 100000"});
    for (auto& p : model.problems()) {
        p.field = "model." + p.field;
        problems.push_back(std::move(p));
    }
    return problems;
}

CriticalSpeedResult critical_speed(const VehicleParams& params, double v_from, double v_to,
                                   const CriticalSpeedOptions& critical_options) {
    std::vector<ParameterProblem> problems;
    if (!(std::isfinite(v_from) && v_from > 0.0))
        problems.push_back({"critical_speed.v_from", v_from, "must be finite and > 0 [m/s]"});
    if (!(std::isfinite(v_to) && v_to > v_from))
        problems.push_back({"critical_speed.v_to", v_to, "must be finite and > v_from [m/s]"});
    for (auto& p : critical_options.problems()) problems.push_back(std::move(p));
    const ModelOptions& options = critical_options.model;
    const double tolerance_m_per_s = critical_options.tolerance_m_per_s;
    const int coarse_steps = critical_options.coarse_steps;
    const CriticalSpeedProgress& progress = critical_options.progress;
    if (problems.empty() && v_to / v_from > kMaxCriticalSpeedRangeRatio)
        problems.push_back({"critical_speed.v_to", v_to,
                            "must be at most " + detail::number_text(kMaxCriticalSpeedRangeRatio) +
                                " x v_from " + detail::number_text(v_from) +
                                " [m/s] (the scan's range ratio)"});
    if (!problems.empty()) throw InvalidParameter(std::move(problems));
    params.validate();

    // Equal steps in log speed: at least coarse_steps, at least kScanStepsPerDecade per
    // decade, so a step is never more than 2.3 % of its speed.
    const int steps = critical_speed_scan_steps(v_from, v_to, coarse_steps);
    const double log_ratio = std::log(v_to / v_from);
    Tracker tracker(params, options);
    Scan scan(tracker, progress, v_from, v_to);
    scan.set_budget(kScanRefinementBudgetPerStep * steps);
    tracker.start(tracker.evaluate(v_from));
    if (progress) progress(v_from, v_from, v_to, tracker.evaluations());
    for (int k = 1; k <= steps; ++k) {
        const double v = k == steps ? v_to : v_from * std::exp(log_ratio * k / steps);
        scan.to(tracker.evaluate(v));
    }

    CriticalSpeedResult result;
    result.tolerance = tolerance_m_per_s;
    const std::vector<Sample>& samples = tracker.samples();

    // Loci on the speed grid.
    const std::size_t n_speeds = samples.size();
    result.speeds.reserve(n_speeds);
    result.loci.resize(static_cast<std::size_t>(tracker.loci()));
    for (ModeLocus& l : result.loci) {
        l.natural_frequency_hz.assign(n_speeds, kNaN);
        l.damped_frequency_hz.assign(n_speeds, kNaN);
        l.damping_ratio.assign(n_speeds, kNaN);
        l.eigenvalue.assign(n_speeds, {kNaN, kNaN});
    }
    // Each locus is named where it is closest to instability: at its oscillatory sample
    // with the smallest |damping ratio| (where it crosses zero, if it does), else at its
    // first sample.
    std::vector<double> name_zeta(result.loci.size(), std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < n_speeds; ++k) {
        const Sample& s = samples[k];
        result.speeds.push_back(s.speed);
        for (std::size_t j = 0; j < s.modes.size(); ++j) {
            const auto l = static_cast<std::size_t>(s.locus_of_mode[j]);
            const Mode& m = s.modes[j];
            ModeLocus& locus = result.loci[l];
            locus.natural_frequency_hz[k] = m.natural_frequency_hz;
            locus.damped_frequency_hz[k] = m.damped_frequency_hz;
            locus.damping_ratio[k] = m.damping_ratio;
            locus.eigenvalue[k] = m.eigenvalue;
            const double z =
                m.oscillatory ? std::abs(m.damping_ratio) : 2.0;  // real: 2 > any |zeta|
            if (locus.description.empty() || z < name_zeta[l]) {
                locus.description = m.description;
                name_zeta[l] = z;
            }
        }
    }

    // First unstable sample.
    std::size_t first_unstable = n_speeds;
    for (std::size_t k = 0; k < n_speeds; ++k) {
        if (any_unstable(samples[k].modes)) {
            first_unstable = k;
            break;
        }
    }
    auto least_damped = [](const std::vector<Mode>& ms) {
        return static_cast<std::size_t>(std::max_element(ms.begin(), ms.end(),
                                                         [](const Mode& a, const Mode& b) {
                                                             return a.eigenvalue.real() <
                                                                    b.eigenvalue.real();
                                                         }) -
                                        ms.begin());
    };
    if (first_unstable == n_speeds) {
        result.status = CriticalSpeedStatus::none_in_range;
    } else if (first_unstable == 0) {
        result.status = CriticalSpeedStatus::unstable_at_start;
        const std::size_t j = least_damped(samples[0].modes);
        result.mode = samples[0].modes[j];
        result.locus = samples[0].locus_of_mode[j];
    } else {
        // Bisection on g(V) = max Re s(V), continuous in V: g(lo) < 0 <= g(hi).
        double lo = samples[first_unstable - 1].speed;
        double hi = samples[first_unstable].speed;
        Sample at_hi = samples[first_unstable];
        // A floor relative to the speed: a bracket cannot narrow below a few ulps, so a
        // tolerance of 1e-14 m/s at 27 m/s would never end. 1e-9 * V is far below any
        // speed the model can tell apart; the loop also ends when the midpoint is an end.
        const double tol = std::max(tolerance_m_per_s, kCriticalSpeedRelativeFloor * hi);
        while (hi - lo > tol) {
            const double v_mid = 0.5 * (lo + hi);
            if (!(v_mid > lo && v_mid < hi)) break;
            Sample mid = tracker.evaluate(v_mid);
            if (any_unstable(mid.modes)) {
                hi = mid.speed;
                at_hi = std::move(mid);
            } else {
                lo = mid.speed;
            }
        }
        result.status = CriticalSpeedStatus::found;
        result.bracket_low = lo;
        result.bracket_high = hi;
        result.critical_speed = 0.5 * (lo + hi);
        const std::size_t j = least_damped(at_hi.modes);
        result.mode = at_hi.modes[j];
        // The locus: the mode of the first unstable grid sample most like it.
        const Sample& grid = samples[first_unstable];
        double best = -1.0;
        for (std::size_t i = 0; i < grid.modes.size(); ++i) {
            const double q = modal_assurance(grid.modes[i].shape, result.mode->shape);
            if (q > best) {
                best = q;
                result.locus = grid.locus_of_mode[i];
            }
        }
        if (result.locus >= 0)
            result.loci[static_cast<std::size_t>(result.locus)].description =
                result.mode->description;
    }
    result.evaluations = tracker.evaluations();
    result.min_tracking_mac = tracker.min_mac();
    return result;
}

}  // namespace fr9dof
