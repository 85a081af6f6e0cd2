// Transfer functions, eqs. (18)-(27): one LU factorisation per frequency, two solves.
#include "fr9dof/transfer.hpp"

#include <Eigen/LU>
#include <cmath>

namespace fr9dof {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
using Matrix9c = Eigen::Matrix<std::complex<double>, 9, 9>;
using Vector8c = Eigen::Matrix<std::complex<double>, 8, 1>;
using Vector4c = Eigen::Matrix<std::complex<double>, 4, 1>;

Vector4c delay_vector(const VehicleModel& m, double omega) {
    // eq. (25): U_i = exp(+- j w l_i / V); FR9DOF's sign (+) advances instead of delays [D9].
    const double s = m.options.corrections.delay_lags ? -1.0 : 1.0;
    Vector4c u;
    for (int i = 0; i < 4; ++i) {
        const double ph = s * omega * m.axle_delay_distance[i] / m.speed;
        u(i) = {std::cos(ph), std::sin(ph)};
    }
    return u;
}
}  // namespace

Vector9c input_vector(const VehicleModel& m, TrackInput input, double omega) {
    const Vector4c u4 = delay_vector(m, omega);
    const std::complex<double> jw(0.0, omega);
    if (input == TrackInput::crosslevel)
        return (m.crosslevel_constant.cast<std::complex<double>>() +
                jw * m.crosslevel_rate.cast<std::complex<double>>()) * u4;
    Vector8c u8;
    for (int i = 0; i < 4; ++i) u8(2 * i) = u8(2 * i + 1) = u4(i);  // UR(1)=UR(2)=1, ...
    return (m.alignment_constant.cast<std::complex<double>>() +
            jw * m.alignment_rate.cast<std::complex<double>>()) * u8;
}

TransferSolver::TransferSolver(const VehicleModel& model) : model_(model) {}

double TransferSolver::omega_of(double f_hz) const noexcept {
    // FR9DOF's transfer loop uses W = FR * 6.2832 [D7].
    return model_.options.corrections.exact_two_pi ? kTwoPi * f_hz : 6.2832 * f_hz;
}

TransferPoint TransferSolver::solve(double f_hz) const {
    TransferPoint p;
    p.f_hz = f_hz;
    p.omega = omega_of(f_hz);
    const double w = p.omega;
    Matrix9c Z;
    Z.real() = model_.stiffness - w * w * model_.mass;
    Z.imag() = w * model_.damping;
    const Eigen::PartialPivLU<Matrix9c> lu(Z);
    p.rcond = lu.rcond();
    p.alignment.setZero();
    p.crosslevel.setZero();
    if (!(p.rcond >= kSingularRcond)) {  // also catches NaN
        p.singular = true;
        return p;
    }
    p.alignment = lu.solve(input_vector(model_, TrackInput::alignment, w));
    p.crosslevel = lu.solve(input_vector(model_, TrackInput::crosslevel, w));
    if (!p.alignment.allFinite() || !p.crosslevel.allFinite()) {
        p.singular = true;
        p.alignment.setZero();
        p.crosslevel.setZero();
    }
    return p;
}

}  // namespace fr9dof
