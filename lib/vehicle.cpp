// The 9-DOF model of FR9DOF: M, C(V), K and the track input matrices.
// Each entry cites the FR9DOF listing's name (1-based, e.g. K(2,2)) and docs/model.md.
// Indices here are 0-based: FR9DOF K(i,j) is k(i-1, j-1).
#include "fr9dof/vehicle.hpp"

#include "fr9dof/creep.hpp"
#include "detail/model_builder.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fr9dof {

namespace {

using D = Dimension;

#define FR9DOF_FIELD(sec, path, sym, desc, dim, expr) \
    ParameterField { sec, path, sym, desc, dim, [](VehicleParams& p) -> double& { return expr; } }

std::vector<ParameterField> make_fields() {
    const char* mp = "MASS PROPERTIES";
    const char* sp = "STIFFNESS PROPERTIES";
    const char* dp = "DAMPING PROPERTIES";
    const char* gp = "DIMENSIONS";
    const char* wp = "WHEEL CHARACTERISTICS";
    const char* cp = "CREEP COEFFICIENTS";
    std::vector<ParameterField> f = {
        FR9DOF_FIELD(mp, "car_body/mass", "XMC", "mass of the car body", D::mass, p.car_body_mass),
        FR9DOF_FIELD(mp, "bolster/mass", "XMB", "mass of the bolster", D::mass, p.bolster_mass),
        FR9DOF_FIELD(mp, "sideframe/mass", "XMS", "mass of the sideframe", D::mass, p.sideframe_mass),
        FR9DOF_FIELD(mp, "wheelset/mass", "XMW", "mass of the wheelset", D::mass, p.wheelset_mass),
        FR9DOF_FIELD(mp, "car_body/yaw_inertia", "XIC2", "moment of inertia of the car body in yaw", D::inertia, p.car_body_yaw_inertia),
        FR9DOF_FIELD(mp, "car_body/roll_inertia", "XIC3", "moment of inertia of the car body in roll", D::inertia, p.car_body_roll_inertia),
        FR9DOF_FIELD(mp, "car_body/product_of_inertia", "XIC23", "cross product of inertia for car body", D::inertia, p.car_body_product_of_inertia),
        FR9DOF_FIELD(mp, "bolster/yaw_inertia", "XIB2", "moment of inertia of the bolster in yaw", D::inertia, p.bolster_yaw_inertia),
        FR9DOF_FIELD(mp, "bolster/roll_inertia", "XIB3", "moment of inertia of the bolster in roll", D::inertia, p.bolster_roll_inertia),
        FR9DOF_FIELD(mp, "sideframe/yaw_inertia", "XIS2", "moment of inertia of the sideframe in yaw", D::inertia, p.sideframe_yaw_inertia),
        FR9DOF_FIELD(mp, "wheelset/axle_inertia", "XIW1", "moment of inertia of the wheelset about axle", D::inertia, p.wheelset_axle_inertia),
        FR9DOF_FIELD(mp, "wheelset/yaw_inertia", "XIW2", "moment of inertia of the wheelset in yaw", D::inertia, p.wheelset_yaw_inertia),

        FR9DOF_FIELD(sp, "front_suspension/lateral_stiffness", "XKXF", "lateral stiffness, sideframe to bolster -front-", D::linear_stiffness, p.front.lateral_stiffness),
        FR9DOF_FIELD(sp, "rear_suspension/lateral_stiffness", "XKXR", "lateral stiffness, sideframe to bolster -rear-", D::linear_stiffness, p.rear.lateral_stiffness),
        FR9DOF_FIELD(sp, "front_suspension/vertical_stiffness", "XKYF", "vertical stiffness, sideframe to bolster -front-", D::linear_stiffness, p.front.vertical_stiffness),
        FR9DOF_FIELD(sp, "rear_suspension/vertical_stiffness", "XKYR", "vertical stiffness, sideframe to bolster -rear-", D::linear_stiffness, p.rear.vertical_stiffness),
        FR9DOF_FIELD(sp, "front_suspension/centerplate_stiffness", "XKTCPF", "centerplate stiffness -front-", D::angular_stiffness, p.front.centerplate_stiffness),
        FR9DOF_FIELD(sp, "rear_suspension/centerplate_stiffness", "XKTCPR", "centerplate stiffness -rear-", D::angular_stiffness, p.rear.centerplate_stiffness),
        FR9DOF_FIELD(sp, "front_suspension/warp_stiffness", "XKTWF", "truck warping stiffness -front-", D::angular_stiffness, p.front.warp_stiffness),
        FR9DOF_FIELD(sp, "rear_suspension/warp_stiffness", "XKTWR", "truck warping stiffness -rear-", D::angular_stiffness, p.rear.warp_stiffness),

        FR9DOF_FIELD(dp, "front_suspension/warp_damping", "DTWF", "warping damping -front-", D::angular_damping, p.front.warp_damping),
        FR9DOF_FIELD(dp, "rear_suspension/warp_damping", "DTWR", "warping damping -rear-", D::angular_damping, p.rear.warp_damping),
        FR9DOF_FIELD(dp, "front_suspension/lateral_damping", "DXF", "lateral sideframe to bolster damping -front-", D::linear_damping, p.front.lateral_damping),
        FR9DOF_FIELD(dp, "rear_suspension/lateral_damping", "DXR", "lateral sideframe to bolster damping -rear-", D::linear_damping, p.rear.lateral_damping),
        FR9DOF_FIELD(dp, "front_suspension/vertical_damping", "DYF", "vertical sideframe to bolster damping -front-", D::linear_damping, p.front.vertical_damping),
        FR9DOF_FIELD(dp, "rear_suspension/vertical_damping", "DYR", "vertical sideframe to bolster damping -rear-", D::linear_damping, p.rear.vertical_damping),
        FR9DOF_FIELD(dp, "front_suspension/centerplate_damping", "DTCPF", "centerplate damping -front-", D::angular_damping, p.front.centerplate_damping),
        FR9DOF_FIELD(dp, "rear_suspension/centerplate_damping", "DTCPR", "centerplate damping -rear-", D::angular_damping, p.rear.centerplate_damping),

        FR9DOF_FIELD(gp, "truck_geometry/semi_gauge", "A", "semi-distance between wheel contact points", D::length, p.semi_gauge),
        FR9DOF_FIELD(gp, "truck_geometry/semi_sideframe_spacing", "D", "semi-spacing of sideframe centers of gravity", D::length, p.semi_sideframe_spacing),
        FR9DOF_FIELD(gp, "car_body/cg_height", "HCG", "vertical distance between truck cg and body cg", D::length, p.cg_height),
        FR9DOF_FIELD(gp, "truck_geometry/semi_wheelbase", "TL", "semi truck wheelbase", D::length, p.semi_wheelbase),
        FR9DOF_FIELD(gp, "car_body/front_truck_distance", "CLF", "distance from body cg to front truck", D::length, p.front_truck_distance),
        FR9DOF_FIELD(gp, "car_body/rear_truck_distance", "CLR", "distance from body cg to rear truck", D::length, p.rear_truck_distance),
        FR9DOF_FIELD(gp, "wheelset/rolling_radius", "RO", "wheel rolling radius", D::length, p.wheel_radius),

        FR9DOF_FIELD(wp, "wheel_rail/axles/0/roll_coefficient", "GAM1", "roll coefficient, axle 1", D::dimensionless, p.axles[0].roll_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/1/roll_coefficient", "GAM2", "roll coefficient, axle 2", D::dimensionless, p.axles[1].roll_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/2/roll_coefficient", "GAM3", "roll coefficient, axle 3", D::dimensionless, p.axles[2].roll_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/3/roll_coefficient", "GAM4", "roll coefficient, axle 4", D::dimensionless, p.axles[3].roll_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/0/contact_angle_coefficient", "BDEL1", "contact angle coefficient, axle 1", D::dimensionless, p.axles[0].contact_angle_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/1/contact_angle_coefficient", "BDEL2", "contact angle coefficient, axle 2", D::dimensionless, p.axles[1].contact_angle_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/2/contact_angle_coefficient", "BDEL3", "contact angle coefficient, axle 3", D::dimensionless, p.axles[2].contact_angle_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/3/contact_angle_coefficient", "BDEL4", "contact angle coefficient, axle 4", D::dimensionless, p.axles[3].contact_angle_coefficient),
        FR9DOF_FIELD(wp, "wheel_rail/axles/0/initial_contact_angle", "DELO1", "initial wheel/rail contact angle, axle 1", D::dimensionless, p.axles[0].initial_contact_angle),
        FR9DOF_FIELD(wp, "wheel_rail/axles/1/initial_contact_angle", "DELO2", "initial wheel/rail contact angle, axle 2", D::dimensionless, p.axles[1].initial_contact_angle),
        FR9DOF_FIELD(wp, "wheel_rail/axles/2/initial_contact_angle", "DELO3", "initial wheel/rail contact angle, axle 3", D::dimensionless, p.axles[2].initial_contact_angle),
        FR9DOF_FIELD(wp, "wheel_rail/axles/3/initial_contact_angle", "DELO4", "initial wheel/rail contact angle, axle 4", D::dimensionless, p.axles[3].initial_contact_angle),
        FR9DOF_FIELD(wp, "wheel_rail/axles/0/conicity", "ALAM11", "conicity, axle 1", D::dimensionless, p.axles[0].conicity),
        FR9DOF_FIELD(wp, "wheel_rail/axles/1/conicity", "ALAM12", "conicity, axle 2", D::dimensionless, p.axles[1].conicity),
        FR9DOF_FIELD(wp, "wheel_rail/axles/2/conicity", "ALAM13", "conicity, axle 3", D::dimensionless, p.axles[2].conicity),
        FR9DOF_FIELD(wp, "wheel_rail/axles/3/conicity", "ALAM14", "conicity, axle 4", D::dimensionless, p.axles[3].conicity),

        FR9DOF_FIELD(cp, "creep/f11", "F11", "lateral creep coefficient", D::force, p.creep.lateral),
        FR9DOF_FIELD(cp, "creep/f12", "F12", "lateral/spin creep coefficient", D::force_length, p.creep.lateral_spin),
        FR9DOF_FIELD(cp, "creep/f22", "F22", "spin creep coefficient", D::force_length2, p.creep.spin),
        FR9DOF_FIELD(cp, "creep/f33", "F33", "longitudinal creep coefficient", D::force, p.creep.longitudinal),
    };
    return f;
}
#undef FR9DOF_FIELD

}  // namespace

const std::vector<ParameterField>& parameter_fields() {
    static const std::vector<ParameterField> fields = make_fields();
    return fields;
}

namespace {
constexpr double kLargestParameterSi = 1e30;
}  // namespace

std::vector<ParameterProblem> VehicleParams::problems() const {
    std::vector<ParameterProblem> out;
    for (const auto& f : parameter_fields()) {
        const double v = f.get(*this);
        const std::string name(f.path);
        if (!std::isfinite(v)) {
            out.push_back({name, v, "must be a finite number"});
            continue;
        }
        // The model multiplies up to four parameters (e.g. XMC HCG^2 g): beyond 1e30 in SI
        // units their products leave double's range or its eigen solver's reach, and a run
        // failed unlocated (issue 23: cg_height 1e300 "did not converge at V = ...").
        if (std::fabs(v) > kLargestParameterSi) {
            out.push_back({name, v,
                           "is beyond any car: its magnitude in SI units must not exceed 1e30 "
                           "(the model's products of parameters would overflow)"});
            continue;
        }
        const std::string_view sym = f.symbol;
        const bool positive = sym == "XMC" || sym == "XMB" || sym == "XMS" || sym == "XMW" ||
                              sym == "XIC2" || sym == "XIC3" || sym == "TL" || sym == "D" ||
                              sym == "RO" || sym == "A" || sym == "CLF" || sym == "CLR" ||
                              sym == "XKYF" || sym == "XKYR";
        const bool non_negative =
            f.dimension == Dimension::linear_stiffness || f.dimension == Dimension::angular_stiffness ||
            f.dimension == Dimension::linear_damping || f.dimension == Dimension::angular_damping ||
            f.dimension == Dimension::inertia || sym == "HCG" || sym.substr(0, 1) == "F" ||
            sym.substr(0, 4) == "ALAM";
        if (positive && !(v > 0)) {
            out.push_back({name, v, "must be > 0"});
        } else if (non_negative && sym != "XIC23" && v < 0) {
            out.push_back({name, v, "must be >= 0"});
        }
        if (sym.substr(0, 4) == "DELO" && !(std::fabs(v) < 1.5707963267948966))
            out.push_back({name, v, "must be a contact angle below pi/2 rad"});
    }
    // Mass matrix must be positive definite: the car body yaw-roll block.
    if (std::isfinite(car_body_product_of_inertia) && car_body_yaw_inertia > 0 &&
        car_body_roll_inertia > 0 &&
        car_body_product_of_inertia * car_body_product_of_inertia >=
            car_body_yaw_inertia * car_body_roll_inertia)
        out.push_back({"car_body/product_of_inertia", car_body_product_of_inertia,
                       "must satisfy XIC23^2 < XIC2 * XIC3 (positive definite inertia)"});
    return out;
}

void VehicleParams::validate() const {
    auto p = problems();
    if (!p.empty()) throw InvalidParameter(std::move(p));
}

Corrections Corrections::for_formulation(Formulation f) noexcept {
    Corrections c;
    if (f == Formulation::fr9dof) {
        c.symmetric_mass = false;
        c.trailing_alignment_lever = false;
        c.per_axle_alignment_columns = false;
        c.complex_force_product = false;
        c.no_static_force_in_transfer = false;
        c.warp_rate_spin_force = false;
        c.exact_two_pi = false;
        c.crosslevel_psd_two_pi = false;
        c.delay_lags = false;
    }
    return c;
}

const std::vector<CorrectionField>& correction_fields() {
    static const std::vector<CorrectionField> f = {
        {"D1", "symmetric_mass", "M(9,7) = M(7,9); FR9DOF sets it from M(7,8)", &Corrections::symmetric_mass},
        {"D2", "trailing_alignment_lever", "trailing wheelsets' yaw alignment input with lever -TL; FR9DOF uses +TL", &Corrections::trailing_alignment_lever},
        {"D3", "per_axle_alignment_columns", "alignment columns 2i-1, 2i with axle i's coefficients; FR9DOF fills axles 1,2,3,4,1,2,3,4", &Corrections::per_axle_alignment_columns},
        {"D4", "complex_force_product", "contact forces as the complex product (a + j b) X; FR9DOF mixes real and imaginary parts", &Corrections::complex_force_product},
        {"D5", "no_static_force_in_transfer", "no static wheel force in the force transfer functions; FR9DOF adds it", &Corrections::no_static_force_in_transfer},
        {"D6", "warp_rate_spin_force", "warp rate enters the contact force (TERM38); FR9DOF never sets TERM38", &Corrections::warp_rate_spin_force},
        {"D7", "exact_two_pi", "w = 2 pi f in the transfer functions; FR9DOF uses 6.2832 f", &Corrections::exact_two_pi},
        {"D8", "crosslevel_psd_two_pi", "crosslevel temporal psd with 2 pi (eq. 16); FR9DOF uses 1.28 pi", &Corrections::crosslevel_psd_two_pi},
        {"D9", "delay_lags", "wheelset delay exp(-j w l/V); FR9DOF's exp(+j w l/V) advances the rear axles", &Corrections::delay_lags},
    };
    return f;
}

Formulation formulation_of(const Corrections& c) noexcept {
    int off = 0;
    for (const auto& f : correction_fields()) off += c.*f.member ? 0 : 1;
    return off >= 5 ? Formulation::fr9dof : Formulation::corrected;
}

ModelOptions ModelOptions::for_formulation(Formulation f) noexcept {
    ModelOptions o;
    o.corrections = Corrections::for_formulation(f);
    return o;
}

std::string_view to_string(Formulation f) noexcept {
    return f == Formulation::fr9dof ? "fr9dof" : "corrected";
}

std::optional<Formulation> formulation_from_string(std::string_view name) noexcept {
    for (const Formulation f : {Formulation::fr9dof, Formulation::corrected})
        if (name == to_string(f)) return f;
    return std::nullopt;
}

const std::array<std::string_view, kDofs>& dof_names() noexcept {
    static const std::array<std::string_view, kDofs> names = {
        "front_truck_lateral", "front_truck_yaw", "front_truck_warp",
        "rear_truck_lateral",  "rear_truck_yaw",  "rear_truck_warp",
        "car_body_lateral",    "car_body_yaw",    "car_body_roll"};
    return names;
}

Dimension dof_dimension(int dof) noexcept {
    return (dof == 0 || dof == 3 || dof == 6) ? Dimension::length : Dimension::dimensionless;
}

double matrix_entry_si_factor(int row, int col, UnitSystem system) noexcept {
    const double force = si_factor(Dimension::force, system);
    const double length = si_factor(Dimension::length, system);
    const double row_factor = dof_dimension(row) == Dimension::length ? force : force * length;
    const double col_factor = dof_dimension(col) == Dimension::length ? length : 1.0;
    return row_factor / col_factor;
}

double matrix_entry_from_si_multiplier(int row, int col, UnitSystem system) noexcept {
    const Dimension equation =
        dof_dimension(row) == Dimension::length ? Dimension::force : Dimension::force_length;
    return si_factor(dof_dimension(col), system) / si_factor(equation, system);
}

VehicleParams convert(const VehicleParams& p, UnitSystem from, UnitSystem to) {
    VehicleParams q = p;
    for (const auto& f : parameter_fields())
        f.ref(q) = from_si(to_si(f.get(p), f.dimension, from), f.dimension, to);
    return q;
}

VehicleParams sample_hopper_car() {
    // Manual chapter 4, "EXAMPLE PROBLEM TYPICAL OF OPEN HOPPER CARS" (US units).
    VehicleParams p{};
    p.car_body_mass = 1102;  p.bolster_mass = 36.1;  p.sideframe_mass = 24;  p.wheelset_mass = 76.6;
    p.car_body_yaw_inertia = 234000;  p.car_body_roll_inertia = 13000;
    p.car_body_product_of_inertia = 0;
    p.bolster_yaw_inertia = 178.6;  p.bolster_roll_inertia = 178.6;
    p.sideframe_yaw_inertia = 77.6;  p.wheelset_axle_inertia = 53.1;  p.wheelset_yaw_inertia = 448.5;
    for (Suspension* s : {&p.front, &p.rear}) {
        s->lateral_stiffness = 24000;  s->vertical_stiffness = 265800;
        s->centerplate_stiffness = 0;  s->warp_stiffness = 3.81e6;
        s->warp_damping = 13220;  s->lateral_damping = 9520;  s->vertical_damping = 3035;
        s->centerplate_damping = 2220;
    }
    p.semi_gauge = 2.46;  p.semi_sideframe_spacing = 3.25;  p.cg_height = 2.99;
    p.semi_wheelbase = 2.833;  p.front_truck_distance = 16.85;  p.rear_truck_distance = 16.85;
    p.wheel_radius = 1.375;
    for (auto& a : p.axles) a = AxleContact{0.05, 0.0, 0.05, 0.05};
    p.creep = CreepCoefficients{635900, 3633, 24.1, 658000};
    return convert(p, UnitSystem::US, UnitSystem::SI);
}

// ---------------------------------------------------------------------------------------------
// build_model and its builders, one per part of the model (docs/model.md, "Where each term
// is built"). Every builder writes or adds to entries of a zeroed matrix; each entry keeps
// FR9DOF's arithmetic, operand for operand, so the model is bit for bit what the single
// function computed (where an entry is shared by two builders, the first term of the sum
// is laid down by the builder that runs first and the second continues the sum).

namespace {

/// The FR9DOF names of the parameters (listing EQUIVALENCE statements; docs/model.md
/// sec. 2, "Notation") and the loads of eq. (L1): what every builder reads.
template <class T>
struct ListingNames {
    T MW, IWX, IWY, MB, IBY, IBZ, MSF, ISFY, MC, ICY, ICZ, ICYZ;  // masses, inertias
    T L1, Dd, R0, X, H2, L2, L3;                                  // TL, D, RO, A, HCG, CLF, CLR
    T F11, F12, F22, F33;                                         // creep coefficients
    T KXF, KXR, KYF, KYR, KTHBF, KTHBR, KTHWF, KTHWR;             // suspension stiffness
    T DXF, DXR, DYF, DYR, DTHBF, DTHBR, DTHWF, DTHWR;             // suspension damping
    T GAM[4], DT[4], DL0[4], LB[4];  // per axle: A1i = Gamma, DT1i = Delta, DL0i, LB1i = lambda
    T WF, WR;                        // axle loads (L1)
    T DELOF, DELOR;                  // static deflections of the vertical springs
};

template <class T, class Lift>
ListingNames<T> listing_names(const VehicleParams& prm, const T& g, const Lift& lift) {
    ListingNames<T> n;
    n.MW = lift(prm.wheelset_mass);  n.IWX = lift(prm.wheelset_axle_inertia);  n.IWY = lift(prm.wheelset_yaw_inertia);
    n.MB = lift(prm.bolster_mass);  n.IBY = lift(prm.bolster_yaw_inertia);  n.IBZ = lift(prm.bolster_roll_inertia);
    n.MSF = lift(prm.sideframe_mass);  n.ISFY = lift(prm.sideframe_yaw_inertia);
    n.MC = lift(prm.car_body_mass);  n.ICY = lift(prm.car_body_yaw_inertia);
    n.ICZ = lift(prm.car_body_roll_inertia);  n.ICYZ = lift(prm.car_body_product_of_inertia);
    n.L1 = lift(prm.semi_wheelbase);  n.Dd = lift(prm.semi_sideframe_spacing);  n.R0 = lift(prm.wheel_radius);
    n.X = lift(prm.semi_gauge);  n.H2 = lift(prm.cg_height);  n.L2 = lift(prm.front_truck_distance);
    n.L3 = lift(prm.rear_truck_distance);
    n.F11 = lift(prm.creep.lateral);  n.F12 = lift(prm.creep.lateral_spin);  n.F22 = lift(prm.creep.spin);
    n.F33 = lift(prm.creep.longitudinal);
    const Suspension& sf = prm.front;
    const Suspension& sr = prm.rear;
    n.KXF = lift(sf.lateral_stiffness);  n.KXR = lift(sr.lateral_stiffness);
    n.KYF = lift(sf.vertical_stiffness);  n.KYR = lift(sr.vertical_stiffness);
    n.KTHBF = lift(sf.centerplate_stiffness);  n.KTHBR = lift(sr.centerplate_stiffness);
    n.KTHWF = lift(sf.warp_stiffness);  n.KTHWR = lift(sr.warp_stiffness);
    n.DXF = lift(sf.lateral_damping);  n.DXR = lift(sr.lateral_damping);
    n.DYF = lift(sf.vertical_damping);  n.DYR = lift(sr.vertical_damping);
    n.DTHBF = lift(sf.centerplate_damping);  n.DTHBR = lift(sr.centerplate_damping);
    n.DTHWF = lift(sf.warp_damping);  n.DTHWR = lift(sr.warp_damping);
    for (int i = 0; i < 4; ++i) {
        n.GAM[i] = lift(prm.axles[i].roll_coefficient);
        n.DT[i] = lift(prm.axles[i].contact_angle_coefficient);
        n.DL0[i] = lift(prm.axles[i].initial_contact_angle);
        n.LB[i] = lift(prm.axles[i].conicity);
    }
    const T MC = n.MC, MB = n.MB, L2 = n.L2, L3 = n.L3;
    // Axle load and wheel load (listing 00190000): FR9DOF takes a quarter of the car weight
    // per axle for both trucks (WR = WF), docs/model.md eq. (L1).
    // static_axle_load() of fr9dof/creep.hpp, operand for operand: (4 MW + 4 MSF + MC + 2 MB) / 4 g.
    n.WF = (4 * n.MW + 4 * n.MSF + n.MC + 2 * n.MB) / 4 * g;
    n.WR = n.WF;
    // Static deflections of the vertical springs (DELOF, DELOR): g/2 = FR9DOF's 16.1.
    n.DELOF = g / 2 * (L3 * MC + (L2 + L3) * MB) / n.KYF / (L2 + L3);
    n.DELOR = g / 2 * (L2 * MC + (L2 + L3) * MB) / n.KYR / (L2 + L3);
    return n;
}

/// The speed-dependent creep and gyroscopic terms of VEL (docs/model.md sec. 2.3), shared
/// by C(V) (add_creep_damping) and the alignment rate input (build_alignment_input).
template <class T>
struct CreepRateTerms {
    T T88;  ///< IWX V / (R0 X): gyroscopic (TERM83/TERM88) [R3]
    T T93;  ///< 2 R0 F12 / (V X)
    T T94;  ///< 4 L1^2 F11 / V
    T T96;  ///< 4 F12 / V
    T T98;  ///< 4 (F22 + X^2 F33) / V
    T T99;  ///< 2 F11 R0 L1 / (X V)
};

template <class T>
CreepRateTerms<T> creep_rate_terms(const ListingNames<T>& n, const T& V) {
    const T IWX = n.IWX, R0 = n.R0, X = n.X, L1 = n.L1, F11 = n.F11, F12 = n.F12,
                 F22 = n.F22, F33 = n.F33;
    CreepRateTerms<T> t;
    t.T88 = IWX * V / (R0 * X);          // gyroscopic (TERM83/TERM88) [R3]
    t.T93 = 2 * R0 * F12 / (V * X);
    t.T94 = 4 * L1 * L1 * F11 / V;
    t.T96 = 4 * F12 / V;
    t.T98 = 4 * (F22 + X * X * F33) / V;
    t.T99 = 2 * F11 * R0 * L1 / (X * V);
    return t;
}

/// Mass matrix M (SETUP; docs/model.md sec. 2.1): FR9DOF M(1,1)..M(9,9), the rear truck
/// block a copy of the front one, reconstructions R1 (M(2,2)) and R2 (M(9,9)), and M(9,7)
/// from M(7,8) (fr9dof) or M(7,9) (corrected) [D1]. Writes every non-zero entry of a zeroed M.
template <class T>
void build_mass_matrix(const ListingNames<T>& n, const Corrections& cor, FixedMatrix<T, 9, 9>& M) {
    const T MW = n.MW, IWY = n.IWY, MB = n.MB, IBY = n.IBY, IBZ = n.IBZ, MSF = n.MSF,
                 ISFY = n.ISFY, MC = n.MC, ICY = n.ICY, ICZ = n.ICZ, ICYZ = n.ICYZ;
    const T L1 = n.L1, Dd = n.Dd, H2 = n.H2, L2 = n.L2, L3 = n.L3;
    M(0, 0) = 2 * (MSF + MW);                                            // M(1,1)
    M(1, 1) = 2 * (IWY + ISFY + Dd * Dd * MSF + L1 * L1 * MW) + IBY;     // M(2,2) [R1]
    M(1, 2) = IBY + 2 * IWY + 2 * MSF * Dd * Dd;                         // M(2,3)
    M(2, 2) = M(1, 2);
    M(2, 1) = M(1, 2);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(3 + i, 3 + j) = M(i, j);           // rear truck = front
    M(6, 6) = MC + 2 * MB;                                               // M(7,7)
    M(6, 7) = MB * (L2 - L3);                                            // M(7,8)
    M(6, 8) = 2 * H2 * MB;                                               // M(7,9)
    M(7, 6) = M(6, 7);
    M(7, 7) = ICY + MB * (L2 * L2 + L3 * L3);                            // M(8,8)
    M(7, 8) = -ICYZ + MB * (L2 - L3) * H2;                               // M(8,9)
    M(8, 6) = cor.symmetric_mass ? M(6, 8) : M(6, 7);                    // M(9,7) [D1]
    M(8, 7) = M(7, 8);
    M(8, 8) = ICZ + 2 * IBZ + 2 * H2 * H2 * MB;                          // M(9,9) [R2]
}

/// Suspension damping of C, velocity independent: the lateral (DXF, DXR), vertical (DYF,
/// DYR), centerplate (DTHBF, DTHBR) and warp (DTHWF, DTHWR) dampers (SETUP; docs/model.md
/// sec. 2.2), and the suspension terms that lead the truck entries of sec. 2.3: 2 DXF of
/// C(1,1), DTHBF of C(2,2), C(2,3), C(3,2) and DTHWF + DTHBF of C(3,3) [R6] (rear alike).
/// Call on a zeroed C, before add_creep_damping, which completes those truck entries.
template <class T>
void add_suspension_damping(const ListingNames<T>& n, FixedMatrix<T, 9, 9>& C) {
    const T L1 = n.L1, Dd = n.Dd, X = n.X, H2 = n.H2, L2 = n.L2, L3 = n.L3;
    const T DXF = n.DXF, DXR = n.DXR, DYF = n.DYF, DYR = n.DYR, DTHBF = n.DTHBF,
                 DTHBR = n.DTHBR, DTHWF = n.DTHWF, DTHWR = n.DTHWR;
    const T A11 = n.GAM[0], A12 = n.GAM[1], A13 = n.GAM[2], A14 = n.GAM[3];
    C(0, 6) = -2 * DXF;                                                  // C(1,7)
    C(0, 7) = -2 * DXF * L2;                                             // C(1,8)
    C(0, 8) = -2 * DXF * H2;                                             // C(1,9)
    C(1, 7) = -DTHBF;                                                    // C(2,8)
    C(1, 8) = -DYF * L1 * Dd * Dd / X * (A11 - A12);                     // C(2,9)
    C(2, 7) = C(1, 7);                                                   // C(3,8)
    C(3, 6) = -2 * DXR;                                                  // C(4,7)
    C(3, 7) = 2 * DXR * L3;                                              // C(4,8)
    C(3, 8) = -2 * DXR * H2;                                             // C(4,9)
    C(4, 7) = -DTHBR;                                                    // C(5,8)
    C(4, 8) = -DYR * L1 * Dd * Dd / X * (A13 - A14);                     // C(5,9)
    C(5, 7) = C(4, 7);                                                   // C(6,8)
    C(6, 6) = 2 * (DXF + DXR);                                           // C(7,7)
    C(6, 0) = -2 * DXF;                                                  // C(7,1)
    C(6, 3) = -2 * DXR;                                                  // C(7,4)
    C(6, 7) = 2 * (DXF * L2 - DXR * L3);                                 // C(7,8)
    C(6, 8) = 2 * H2 * (DXF + DXR);                                      // C(7,9)
    C(7, 7) = DTHBF + DTHBR + 2 * (DXR * L3 * L3 + DXF * L2 * L2);       // C(8,8)
    C(7, 8) = 2 * H2 * (DXF * L2 - DXR * L3);                            // C(8,9)
    C(7, 6) = C(6, 7);                                                   // C(8,7)
    C(7, 0) = -2 * DXF * L2;                                             // C(8,1)
    C(7, 3) = 2 * DXR * L3;                                              // C(8,4)
    C(7, 1) = -DTHBF;                                                    // C(8,2)
    C(7, 2) = C(7, 1);                                                   // C(8,3)
    C(7, 4) = -DTHBR;                                                    // C(8,5)
    C(7, 5) = C(7, 4);                                                   // C(8,6)
    C(8, 0) = -2 * H2 * DXF - Dd * Dd / X * (A11 + A12) * DYF;           // C(9,1)
    C(8, 1) = -Dd * Dd * L1 / X * (A11 - A12) * DYF;                     // C(9,2)
    C(8, 3) = -2 * H2 * DXR - Dd * Dd / X * (A13 + A14) * DYR;           // C(9,4)
    C(8, 4) = -Dd * Dd * L1 / X * (A13 - A14) * DYR;                     // C(9,5)
    C(8, 6) = 2 * H2 * (DXF + DXR);                                      // C(9,7)
    C(8, 7) = 2 * H2 * (DXF * L2 - DXR * L3);                            // C(9,8)
    C(8, 8) = 2 * Dd * Dd * (DYF + DYR) + 2 * H2 * H2 * (DXF + DXR);     // C(9,9)

    // The suspension terms of the truck entries of VEL (sec. 2.3); add_creep_damping adds
    // the creep and gyroscopic terms after them, in FR9DOF's order.
    struct TruckTerms { int b; T dx, dthb, dthw; };
    const TruckTerms trucks[2] = {{0, DXF, DTHBF, DTHWF}, {3, DXR, DTHBR, DTHWR}};
    for (const auto& t : trucks) {
        const int b = t.b;
        C(b, b) = 2 * t.dx;                                              // C(1,1): 2 DXF
        C(b + 1, b + 1) = t.dthb;                                        // C(2,2): DTHBF [R4]
        C(b + 1, b + 2) = t.dthb;                                        // C(2,3): DTHBF
        C(b + 2, b + 1) = t.dthb;                                        // C(3,2): DTHBF [R5]
        C(b + 2, b + 2) = t.dthw + t.dthb;                               // C(3,3): DTHWF + DTHBF [R6]
    }
}

/// Creep and gyroscopic damping of C, speed dependent: the creep terms / V and the
/// gyroscopic terms x V of the truck blocks (VEL; docs/model.md sec. 2.3; TERM88 [R3],
/// TERM93-TERM99, TERM89-TERM92), reconstructions R4 (C(2,2)) and R5 (C(2,1), C(3,2)).
/// Call after add_suspension_damping: C(1,1), C(2,2), C(2,3), C(3,2), C(3,3) continue the
/// sums it starts (C(1,1) = 4 F11/V + 2 DXF, C(2,2) = DTHBF - ..., and so on).
template <class T>
void add_creep_damping(const ListingNames<T>& n, const CreepRateTerms<T>& r, const T& V, FixedMatrix<T, 9, 9>& C) {
    const T L1 = n.L1, F11 = n.F11;
    const T T88 = r.T88, T93 = r.T93, T94 = r.T94, T96 = r.T96, T98 = r.T98, T99 = r.T99;
    const T A11 = n.GAM[0], A12 = n.GAM[1], A13 = n.GAM[2], A14 = n.GAM[3];
    struct TruckTerms { int b; T gsum, gdif; };
    const TruckTerms trucks[2] = {{0, A11 + A12, A11 - A12},    // TERM91/92
                                  {3, A13 + A14, A13 - A14}};   // TERM89/90
    for (const auto& t : trucks) {
        const int b = t.b;
        C(b, b) = 4 * F11 / V + C(b, b);                                    // C(1,1)
        C(b, b + 2) = T96 - T88 * t.gsum;                                   // C(1,3)
        C(b, b + 1) = C(b, b + 2) + T99 * t.gdif;                           // C(1,2)
        C(b + 1, b + 1) = C(b + 1, b + 1) - T93 * L1 * t.gdif + T98 + T94 + L1 * T99 * t.gsum;  // C(2,2) [R4]
        C(b + 1, b + 2) = C(b + 1, b + 2) - T88 * L1 * t.gdif + T98;       // C(2,3)
        C(b + 2, b) = (T88 - T93) * t.gsum - T96;                           // C(3,1)
        C(b + 1, b) = C(b + 2, b) + T99 * t.gdif;                           // C(2,1) [R5]
        C(b + 2, b + 1) = C(b + 2, b + 1) + (T88 - T93) * L1 * t.gdif + T98;  // C(3,2) [R5]
        C(b + 2, b + 2) = C(b + 2, b + 2) + T98;                            // C(3,3) [R6]
    }
}

/// Suspension stiffness of K: the lateral (KXF, KXR), vertical (KYF, KYR), centerplate
/// (KTHBF, KTHBR) and warp (KTHWF, KTHWR) springs (SETUP; docs/model.md sec. 2.4):
/// K(1,7..9), K(2,8), K(2,9), K(3,8), the car body rows 7-9 with R7, R8, R9, and the spring
/// terms that lead the truck entries shared with add_gravity_and_creep_stiffness: 2 KXF of
/// K(1,1), KTHBF of K(2,2), K(2,3), K(3,2), KTHWF of K(3,3) (which that builder completes as
/// K(3,3) = K(2,3) + KTHWF [R7], the centerplate term coming in through K(2,3)), and the
/// spring part of K(9,9). Call on a zeroed K, before add_gravity_and_creep_stiffness.
template <class T>
void add_suspension_stiffness(const ListingNames<T>& n, FixedMatrix<T, 9, 9>& K) {
    const T L1 = n.L1, Dd = n.Dd, X = n.X, H2 = n.H2, L2 = n.L2, L3 = n.L3;
    const T KXF = n.KXF, KXR = n.KXR, KYF = n.KYF, KYR = n.KYR, KTHBF = n.KTHBF,
                 KTHBR = n.KTHBR, KTHWF = n.KTHWF, KTHWR = n.KTHWR;
    const T* GAM = n.GAM;
    const T A11 = GAM[0], A12 = GAM[1], A13 = GAM[2], A14 = GAM[3];
    struct TruckK { int b; int a1; T kx, kthb, kthw; double sgn_l; };
    // Axle pair (a1, a1+1); sgn_l = +1 front (lever +L2), -1 rear (-L3).
    const TruckK tk[2] = {{0, 0, KXF, KTHBF, KTHWF, +1}, {3, 2, KXR, KTHBR, KTHWR, -1}};
    for (const auto& t : tk) {
        const int b = t.b;
        const T Ga = GAM[t.a1], Gb = GAM[t.a1 + 1];
        K(b, b) = 2 * t.kx;                                                            // K(1,1): 2 KXF
        K(b + 1, b + 1) = t.kthb;                                                      // K(2,2): KTHBF
        K(b + 1, b + 2) = t.kthb;                                                      // K(2,3): KTHBF
        K(b + 2, b + 1) = t.kthb;                                                      // K(3,2): KTHBF
        K(b + 2, b + 2) = t.kthw;                                                      // K(3,3): KTHWF [R7]
        K(b + 1, 7) = -t.kthb;                                                         // K(2,8)
        K(b + 2, 7) = K(b + 1, 7);                                                     // K(3,8) [R7]
        const T kyy = (b == 0) ? KYF : KYR;
        K(b + 1, 8) = -kyy * L1 * Dd * Dd / X * (Ga - Gb);                             // K(2,9)
        K(b, 6) = -2 * t.kx;                                                           // K(1,7)
        K(b, 7) = -2 * t.kx * t.sgn_l * (b == 0 ? L2 : L3);                            // K(1,8), K(4,8)
        K(b, 8) = -2 * t.kx * H2;                                                      // K(1,9)
    }
    K(6, 6) = 2 * (KXF + KXR);                                           // K(7,7)
    K(6, 0) = -2 * KXF;                                                  // K(7,1)
    K(6, 3) = -2 * KXR;                                                  // K(7,4)
    K(6, 7) = 2 * (KXF * L2 - KXR * L3);                                 // K(7,8)
    K(6, 8) = 2 * H2 * (KXF + KXR);                                      // K(7,9)
    K(7, 7) = KTHBF + KTHBR + 2 * (KXR * L3 * L3 + KXF * L2 * L2);       // K(8,8) [R7]
    K(7, 8) = H2 * K(6, 7);                                              // K(8,9) [R7]
    K(7, 6) = K(6, 7);                                                   // K(8,7) [R7]
    K(7, 0) = -2 * KXF * L2;                                             // K(8,1)
    K(7, 3) = 2 * KXR * L3;                                              // K(8,4) [R7]
    K(7, 1) = -KTHBF;                                                    // K(8,2)
    K(7, 2) = K(7, 1);                                                   // K(8,3) [R7]
    K(7, 4) = -KTHBR;                                                    // K(8,5)
    K(7, 5) = K(7, 4);                                                   // K(8,6)
    K(8, 0) = -2 * H2 * KXF - Dd * Dd / X * (A11 + A12) * KYF;           // K(9,1) [R8]
    K(8, 1) = -Dd * Dd * L1 / X * (A11 - A12) * KYF;                     // K(9,2) [R8]
    K(8, 3) = -2 * H2 * KXR - Dd * Dd / X * (A13 + A14) * KYR;           // K(9,4) [R8]
    K(8, 4) = -Dd * Dd * L1 / X * (A13 - A14) * KYR;                     // K(9,5) [R8]
    K(8, 6) = K(6, 8);                                                   // K(9,7) [R7]
    K(8, 7) = K(6, 7) * H2;                                              // K(9,8) [R9]
    K(8, 8) = 2 * (H2 * H2 * (KXF + KXR) + Dd * Dd * (KYF + KYR));       // K(9,9): springs
}

/// Gravity and creep stiffness of K: the gravitational stiffness of the wheel loads (WF,
/// WR through Gamma, Delta and delta_0) and the creep terms (F11, F12, F22, F33) of the
/// truck blocks (SETUP; docs/model.md sec. 2.4), the gravity terms -2 H2 DELOF KYF,
/// -2 H2 DELOR KYR of K(9,9), and K(3,3) = K(2,3) + KTHWF [R7]. K has no speed-dependent
/// terms. Call after add_suspension_stiffness: the truck entries continue its sums.
/// Bit for bit the single expressions of FR9DOF: K(1,1) = 2 (KXF - F12 ... + WF .../(2X))
/// and K(9,9) = 2 (... - H2 DELOF KYF - H2 DELOR KYR) are computed as 2 KXF - 2 F12 ...
/// + WF .../X and 2 (...) - 2 H2 DELOF KYF - ..., which rounds identically: scaling by 2
/// is exact, so 2 fl(a +- b) = fl(2a +- 2b) (outside overflow and the subnormal range).
template <class T>
void add_gravity_and_creep_stiffness(const ListingNames<T>& n, FixedMatrix<T, 9, 9>& K) {
    const T L1 = n.L1, R0 = n.R0, X = n.X, H2 = n.H2;
    const T F11 = n.F11, F12 = n.F12, F22 = n.F22, F33 = n.F33;
    const T KYF = n.KYF, KYR = n.KYR, DELOF = n.DELOF, DELOR = n.DELOR;
    const T *GAM = n.GAM, *DT = n.DT, *DL0 = n.DL0, *LB = n.LB;
    struct TruckK { int b; int a1; T W; };
    // Axle pair (a1, a1+1).
    const TruckK tk[2] = {{0, 0, n.WF}, {3, 2, n.WR}};
    for (const auto& t : tk) {
        const int b = t.b;
        const T Ga = GAM[t.a1], Gb = GAM[t.a1 + 1], Da = DT[t.a1], Db = DT[t.a1 + 1];
        const T La = LB[t.a1], Lb = LB[t.a1 + 1], d0 = DL0[t.a1] + DL0[t.a1 + 1];
        const T W = t.W;
        K(b, b) = K(b, b) - 2 * F12 * (Da + Db) / (X * R0) + W * (Ga + Gb + Da + Db) / X;  // K(1,1)
        K(b, b + 1) = -4 * F11 - 2 * L1 * F12 * (Da - Db) / (X * R0) +
                      L1 * W * (Ga - Gb + Da - Db) / X;                                // K(1,2)
        K(b, b + 2) = -4 * F11;                                                        // K(1,3)
        K(b + 1, b) = W * L1 / X * (Da + Ga - Db - Gb) +
                      2 * (-F22 / R0 / X * (Da + Db) + X * F33 / R0 * (La + Lb) -
                           L1 * F12 / R0 / X * (Da - Db));                             // K(2,1)
        K(b + 1, b + 1) = K(b + 1, b + 1) + 4 * F12 - X * W * d0 +
                          L1 * L1 * W * (Da + Db + Ga + Gb) / X -
                          2 * L1 * F22 * (Da - Db) / (R0 * X) + 2 * X * F33 * L1 * (La - Lb) / R0 -
                          2 * L1 * L1 * F12 * (Da + Db) / (R0 * X);                    // K(2,2)
        K(b + 1, b + 2) = K(b + 1, b + 2) + 4 * F12 - X * W * d0;                      // K(2,3)
        K(b + 2, b) = 2 * X * F33 / R0 * (La + Lb) - 2 * F22 / R0 / X * (Da + Db);     // K(3,1)
        K(b + 2, b + 1) = K(b + 2, b + 1) + 4 * F12 - X * W * d0 -
                          2 * F22 * L1 / R0 / X * (Da - Db) +
                          2 * X * X * F33 * L1 / R0 / X * (La - Lb);                   // K(3,2)
        K(b + 2, b + 2) = K(b + 1, b + 2) + K(b + 2, b + 2);                           // K(3,3) = K(2,3) + KTHWF [R7]
    }
    K(8, 8) = K(8, 8) - 2 * H2 * DELOF * KYF - 2 * H2 * DELOR * KYR;     // K(9,9): gravity
}

/// Alignment input B_a0 (FAR of SETUP) and B_a1 (FAI / w of FREQ) (docs/model.md sec. 3):
/// two columns per wheelset, each with half the axle's coefficients (ALHn1 = GAM/2, EPLn1 =
/// BDEL/2, RHOn1 = ALAM/2); TERM1-TERM8 (FAR), TERM13-TERM20 and TERM75-TERM80 (FAI) with
/// reconstructions R10, defects D2 (trailing yaw lever) and D3 (columns 1-8 filled with
/// axles 1,2,3,4,1,2,3,4 in FR9DOF). Writes both matrices whole.
template <class T>
void build_alignment_input(const ListingNames<T>& n, const CreepRateTerms<T>& r, const T& V,
                           const Corrections& cor, FixedMatrix<T, 9, 8>& Ba, FixedMatrix<T, 9, 8>& Bar) {
    const T L1 = n.L1, Dd = n.Dd, R0 = n.R0, X = n.X;
    const T F11 = n.F11, F12 = n.F12, F22 = n.F22, F33 = n.F33;
    const T KYF = n.KYF, KYR = n.KYR, DYF = n.DYF, DYR = n.DYR, WF = n.WF, WR = n.WR;
    const T *GAM = n.GAM, *DT = n.DT, *LB = n.LB;
    const T T88 = r.T88, T93 = r.T93;
    // FR9DOF fills columns 1-8 with axles 1,2,3,4,1,2,3,4 [D3].
    int col_axle[8];
    for (int c = 0; c < 8; ++c) col_axle[c] = cor.per_axle_alignment_columns ? c / 2 : c % 4;
    const T T13 = 2 * F11 * R0 / (X * V);   // [R10] roll-rate lateral creep
    const T T14 = T93 - T88 - L1 * T13;     // [R10] leading wheelset, yaw row
    const T T20 = T93 - T88 + L1 * T13;     // [R10] trailing wheelset, yaw row
    const T T15 = T93 - T88;                // [R10] warp row
    Ba.setConstant(T(0.0));
    Bar.setConstant(T(0.0));
    for (int c = 0; c < 8; ++c) {
        const int truck = c < 4 ? 0 : 1;
        const int b = 3 * truck;
        const bool leading = (c % 4) < 2;
        const int ax = col_axle[c];
        const T ALH = 0.5 * GAM[ax], EPL = 0.5 * DT[ax], RHO = 0.5 * LB[ax];
        const T W = truck == 0 ? WF : WR;
        const T KY = truck == 0 ? KYF : KYR;
        const T DY = truck == 0 ? DYF : DYR;
        const T T1 = W / X, T2 = 2 * F12 / R0 / X;                         // TERM1/TERM10, TERM2
        const T T3 = -L1 * W / X + 2 * F22 / R0 / X + 2 * L1 * F12 / R0 / X; // TERM3/TERM11
        const T T18 = L1 * W / X + 2 * F22 / R0 / X - 2 * L1 * F12 / R0 / X; // TERM18/TERM19
        const T T4 = L1 * W / X;                                           // TERM4/TERM12
        const T T5 = 2 * X * F33 / R0;                                     // TERM5 = TERM7
        const T T6 = 2 * F22 / R0 / X;                                     // TERM6
        Ba(b, c) = -T1 * (ALH + EPL) + T2 * EPL;                                // FAR(1,j)
        if (leading || !cor.trailing_alignment_lever)
            Ba(b + 1, c) = T3 * EPL - T4 * ALH - T5 * RHO;                      // FAR(2,j) [D2]
        else
            Ba(b + 1, c) = T18 * EPL + T4 * ALH - T5 * RHO;
        Ba(b + 2, c) = T6 * EPL - T5 * RHO;                                     // FAR(3,j)
        Ba(8, c) = Dd * Dd * KY / X * ALH;                                      // FAR(9,j) TERM8/9
        // FAI / w
        Bar(b, c) = -T13 * ALH;                                                 // TERM80 = -TERM13 w
        Bar(b + 1, c) = (leading ? T14 : T20) * ALH;                            // TERM79 / TERM75
        Bar(b + 2, c) = T15 * ALH;                                              // TERM78
        Bar(8, c) = Dd * Dd * DY / X * ALH;                                     // TERM77/76 = TERM16/17 w
    }
}

/// Crosslevel input B_c0 (FCLR, reconstructed [R12]) and B_c1 (FCLI / w of FREQ [R11])
/// (docs/model.md sec. 4): one column per axle, lever +L1 (leading) or -L1 (trailing);
/// TERM21-TERM35, TERM73, TERM74. Writes both matrices whole.
template <class T>
void build_crosslevel_input(const ListingNames<T>& n, const T& V, FixedMatrix<T, 9, 4>& Bc, FixedMatrix<T, 9, 4>& Bcr) {
    const T IWX = n.IWX, L1 = n.L1, Dd = n.Dd, R0 = n.R0, X = n.X;
    const T F11 = n.F11, F12 = n.F12, F22 = n.F22, F33 = n.F33;
    const T KYF = n.KYF, KYR = n.KYR, DYF = n.DYF, DYR = n.DYR, WF = n.WF, WR = n.WR;
    const T *DT = n.DT, *LB = n.LB;
    const T T21 = 2 * F11 * R0 / V;                 // [R11]
    const T T26 = 2 * F12 * R0 / V - IWX * V / R0;  // [R11]
    Bc.setConstant(T(0.0));
    Bcr.setConstant(T(0.0));
    for (int i = 0; i < 4; ++i) {
        const int truck = i < 2 ? 0 : 1;
        const int b = 3 * truck;
        const T lev = (i % 2 == 0) ? L1 : -L1;
        const T W = truck == 0 ? WF : WR;
        const T KY = truck == 0 ? KYF : KYR;
        const T DY = truck == 0 ? DYF : DYR;
        const T T22 = (2 * F12 / R0 - W) * R0 / X;                      // TERM22/29
        const T T24 = (-W * R0 * lev + 2 * F22 + 2 * lev * F12) / X;    // TERM24/25, 30/31
        const T T23 = 2 * F33 * X;                                      // TERM23
        const T T28 = 2 * F22 / X;                                      // TERM28
        Bc(b, i) = T22 * DT[i] - W;                                          // [R12]
        Bc(b + 1, i) = T24 * DT[i] - T23 * LB[i] - lev * W;                  // [R12]
        Bc(b + 2, i) = T28 * DT[i] - T23 * LB[i];                            // [R12]
        Bc(8, i) = Dd * Dd * KY;                                             // TERM32/33 [R12]
        // FCLI / w
        Bcr(b, i) = -T21;                                                    // FCL1(1,j) = -w TERM21
        Bcr(b + 1, i) = T26 - lev * T21;                                     // TERM74 -+ TERM73
        Bcr(b + 2, i) = T26;                                                 // TERM74
        Bcr(8, i) = Dd * Dd * DY;                                            // TERM34/35 * w
    }
}

template <class T, class Lift>
void build_matrices(const VehicleParams& prm, const T& V, const T& g, const ModelOptions& options,
                    const Lift& lift, detail::ModelMatrices<T>& m) {
    const Corrections& cor = options.corrections;
    const ListingNames<T> n = listing_names(prm, g, lift);
    const CreepRateTerms<T> rates = creep_rate_terms(n, V);
    m.speed = V;
    m.axle_delay_distance = {T(0.0), 2 * n.L1, n.L2 + n.L3, 2 * n.L1 + n.L2 + n.L3};
    // T(0.0), not T{}: a dual's default constructor leaves its value undefined.
    for (auto* a : {&m.mass, &m.damping, &m.stiffness}) a->setConstant(T(0.0));
    build_mass_matrix(n, cor, m.mass);                      // M, sec. 2.1
    add_suspension_damping(n, m.damping);                   // C, sec. 2.2 (and 2.3's leads)
    add_creep_damping(n, rates, V, m.damping);              // C(V), sec. 2.3
    add_suspension_stiffness(n, m.stiffness);               // K, sec. 2.4: springs
    add_gravity_and_creep_stiffness(n, m.stiffness);        // K, sec. 2.4: loads and creep
    build_alignment_input(n, rates, V, cor, m.alignment_constant, m.alignment_rate);  // sec. 3
    build_crosslevel_input(n, V, m.crosslevel_constant, m.crosslevel_rate);           // sec. 4
}

}  // namespace

namespace detail {

ModelMatrices<Dual> build_model_dual(const VehicleParams& prm, const Dual& speed,
                                     const ModelOptions& options,
                                     const std::vector<Eigen::VectorXd>& field_seeds) {
    const auto& fields = parameter_fields();
    const Eigen::Index P = speed.derivatives().size();
    if (field_seeds.size() != fields.size())
        throw std::invalid_argument("fr9dof::detail::build_model_dual: one seed per parameter field");
    for (const auto& s : field_seeds)
        if (s.size() != P)
            throw std::invalid_argument("fr9dof::detail::build_model_dual: seeds of unequal sizes");
    // The seed of a field found by its address in prm (parameter_fields() order).
    const auto lift = [&](const double& x) {
        for (std::size_t i = 0; i < fields.size(); ++i)
            if (&fields[i].ref(const_cast<VehicleParams&>(prm)) == &x) return Dual(x, field_seeds[i]);
        throw std::logic_error("fr9dof::detail::build_model_dual: a field without a seed");
    };
    ModelMatrices<Dual> m;
    build_matrices(prm, speed, Dual(options.gravity, Eigen::VectorXd::Zero(P)), options, lift, m);
    return m;
}

}  // namespace detail

std::vector<ParameterProblem> ModelOptions::problems() const {
    std::vector<ParameterProblem> problems;
    if (!std::isfinite(gravity) || !(gravity > 0))
        problems.push_back({"gravity", gravity, "must be > 0"});
    return problems;
}

VehicleModel build_model(const VehicleParams& prm, double speed, const ModelOptions& options) {
    {
        auto problems = prm.problems();
        if (!std::isfinite(speed) || !(speed > 0))
            problems.push_back({"speed", speed, "must be a finite speed > 0"});
        for (auto& p : options.problems()) problems.push_back(std::move(p));
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    detail::ModelMatrices<double> mm;
    build_matrices(prm, speed, options.gravity, options,
                           [](const double& x) { return x; }, mm);
    VehicleModel m{};
    m.speed = mm.speed;
    m.params = prm;
    m.options = options;
    m.axle_delay_distance = mm.axle_delay_distance;
    m.mass = mm.mass;
    m.damping = mm.damping;
    m.stiffness = mm.stiffness;
    m.alignment_constant = mm.alignment_constant;
    m.alignment_rate = mm.alignment_rate;
    m.crosslevel_constant = mm.crosslevel_constant;
    m.crosslevel_rate = mm.crosslevel_rate;
    return m;
}

}  // namespace fr9dof
