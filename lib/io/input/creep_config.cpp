// The "creep" forms of a JSON config: {"from": "manual" | "kalker", ...} instead of the four
// numbers F11..F33 (docs/config.md; the library functions are fr9dof/creep.hpp).
#include "creep_config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "input.hpp"
#include "fr9dof/creep.hpp"
#include "fr9dof/io/creep.hpp"  // FR9DOF_IO_API on creep_text, creep_json

namespace fr9dof::io::detail {

namespace {

using ojson = nlohmann::ordered_json;

std::string describe(const ojson& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_string()) return "the string \"" + printable(v.get<std::string>()) + "\"";
    if (v.is_array()) return "an array";
    if (v.is_object()) return "an object";
    return "the number " + v.dump();
}


class CreepFormReader {
public:
    CreepFormReader(const ojson& v, const std::string& file, Study& s, std::vector<IoError>& e)
        : v_(v), file_(file), s_(s), errors_(e), us_(s.unit_system) {}

    void read() {
        const std::size_t errors_before = errors_.size();
        const auto from = string_key("from");
        if (!from) return;
        std::vector<std::string> known = {"from", "wheel_load", "factor"};
        if (*from == "kalker")
            for (const char* k : {"rail_crown_radius", "wheel_profile_radius", "youngs_modulus",
                                  "poisson_ratio"})
                known.emplace_back(k);
        else if (*from != "manual") {
            error("/creep/from",
                  fmt::format("'{}' is not a creep form: use \"manual\" (the manual's eqs. "
                              "9-12) or \"kalker\" (Kalker's linear theory), or give the four "
                              "numbers f11, f12, f22, f33 without \"from\"{}",
                              printable(*from), did_you_mean(*from, {"manual", "kalker"})));
            return;
        }
        for (const auto& item : v_.items())
            if (std::find(known.begin(), known.end(), item.key()) == known.end())
                error("/creep/" + detail::shown_pointer_token(item.key()),
                      fmt::format("unknown key '{}' of the \"{}\" creep form{}",
                                  printable(item.key()), *from, did_you_mean(item.key(), known)));

        CreepForm form;
        form.theory = *from == "kalker" ? CreepForm::Theory::kalker : CreepForm::Theory::manual;
        form.gravity = s_.analysis.model.gravity;

        // wheel_load: "static" or a load on one wheel.
        double load = std::numeric_limits<double>::quiet_NaN();  // [N]; NaN: not known
        if (!v_.contains("wheel_load")) {
            missing("wheel_load", fmt::format("\"static\" (the car's static wheel load) or the "
                                              "load on one wheel [{}]",
                                              unit_label(Dimension::force, us_)));
        } else if (const auto& w = v_["wheel_load"]; w.is_string()) {
            if (w.get<std::string>() == "static") {
                form.static_wheel_load = true;
                load = static_wheel_load(s_.vehicle, s_.analysis.model.gravity);
                if (!(std::isfinite(load) && load > 0))
                    load = std::numeric_limits<double>::quiet_NaN();  // a bad mass reports itself
            } else {
                error("/creep/wheel_load",
                      fmt::format("'{}' is not a wheel load: use \"static\" or a number [{}]",
                                  printable(w.get<std::string>()),
                                  unit_label(Dimension::force, us_)));
            }
        } else if (auto x = number("wheel_load", Dimension::force)) {
            form.static_wheel_load = false;
            if (*x > 0)
                load = to_si(*x, Dimension::force, us_);
            else
                rule("wheel_load", *x, "must be > 0: the load on one wheel, half the axle load");
        }

        std::optional<double> factor;
        if (!v_.contains("factor"))
            missing("factor", "the share of the theory's values [-], in (0, 1.5] (the manual "
                              "recommends runs at 0.3 to 1)");
        else if (auto x = number("factor", Dimension::dimensionless)) {
            if (*x > 0 && *x <= 1.5)
                factor = *x;
            else
                rule("factor", *x,
                     "must be in (0, 1.5]: a share of the theory's values (the manual "
                     "recommends runs at 0.3 to 1)");
        }

        std::optional<WheelRailContact> contact;
        if (*from == "kalker") contact = read_contact();

        if (errors_.size() != errors_before || std::isnan(load) || !factor) return;
        form.wheel_load = load;
        form.factor = *factor;
        CreepCoefficients creep{};
        if (*from == "manual") {
            creep = manual_creep_coefficients(load, *factor);
        } else {
            if (!contact) return;
            form.contact = *contact;
            try {
                creep = kalker_creep(*contact, load, *factor).creep;
            } catch (const InvalidParameter& e) {
                for (const auto& p : e.problems())
                    error("/creep", fmt::format("the contact ellipse: {} {} {}", p.field,
                                                format_number(p.value), p.rule));
                return;
            }
        }
        // A load that passes its rule (finite, > 0) can still overflow the theory (1e300 lb:
        // P^(4/3) is inf): said here, at the load, so that creep, validate and run agree.
        const std::pair<const char*, double> derived[] = {{"F11", creep.lateral},
                                                          {"F12", creep.lateral_spin},
                                                          {"F22", creep.spin},
                                                          {"F33", creep.longitudinal}};
        for (const auto& [symbol, value] : derived)
            if (!std::isfinite(value)) {
                error("/creep/wheel_load",
                      fmt::format("{}wheel load {} {} gives {} = {}: the creep coefficients "
                                  "overflow (a wheel load of a freight car is 1e3 .. 1e5 lb)",
                                  form.static_wheel_load ? "the static " : "",
                                  format_number(clean_from_si(load, Dimension::force, us_)),
                                  unit_label(Dimension::force, us_), symbol,
                                  format_number(value)));
                return;
            }
        s_.vehicle.creep = creep;
        s_.creep_form = form;
    }

private:
    std::optional<WheelRailContact> read_contact() {
        WheelRailContact c{};
        bool ok = true;
        c.wheel_rolling_radius = s_.vehicle.wheel_radius;
        if (!std::isfinite(c.wheel_rolling_radius) || c.wheel_rolling_radius <= 0)
            ok = false;  // wheelset/rolling_radius reports itself
        auto positive = [&](const char* key, Dimension dim, const char* what) -> double {
            if (!v_.contains(key)) {
                missing(key, fmt::format("{} [{}]", what, unit_label(dim, us_)));
                ok = false;
                return 0;
            }
            auto x = number(key, dim);
            if (!x) {
                ok = false;
                return 0;
            }
            if (!(*x > 0)) {
                rule(key, *x, "must be > 0");
                ok = false;
            }
            return to_si(*x, dim, us_);
        };
        c.rail_crown_radius = positive("rail_crown_radius", Dimension::length,
                                       "transverse radius of the rail head");
        c.youngs_modulus = positive("youngs_modulus", Dimension::pressure,
                                    us_ == UnitSystem::US
                                        ? "Young's modulus of wheel and rail (steel: 30e6 psi "
                                          "= 4.32e9 lb/ft^2)"
                                        : "Young's modulus of wheel and rail (steel: 2.07e11 Pa)");
        if (!v_.contains("poisson_ratio")) {
            missing("poisson_ratio", "Poisson's ratio of wheel and rail [-], in [0, 0.5)");
            ok = false;
        } else if (auto x = number("poisson_ratio", Dimension::dimensionless)) {
            if (*x >= 0 && *x < 0.5)
                c.poisson_ratio = *x;
            else {
                rule("poisson_ratio", *x, "must be in [0, 0.5)");
                ok = false;
            }
        } else {
            ok = false;
        }
        if (!v_.contains("wheel_profile_radius")) {
            missing("wheel_profile_radius",
                    fmt::format("transverse radius of the wheel tread [{}]: null for a cone, > 0 "
                                "convex, < 0 concave",
                                unit_label(Dimension::length, us_)));
            ok = false;
        } else if (v_["wheel_profile_radius"].is_null()) {
            c.wheel_profile_radius = std::numeric_limits<double>::infinity();
        } else if (auto x = number("wheel_profile_radius", Dimension::length, " or null (a cone)")) {
            const double r = to_si(*x, Dimension::length, us_);
            if (*x == 0) {
                rule("wheel_profile_radius", *x,
                     "must not be 0: null for a cone, > 0 convex, < 0 concave");
                ok = false;
            } else if (*x < 0 && c.rail_crown_radius > 0 && -r <= c.rail_crown_radius) {
                rule("wheel_profile_radius", *x,
                     fmt::format("is a concave tread at least as tight as the rail crown (radius "
                                 "{} {}): the radius of a concave tread must exceed the rail "
                                 "crown radius (the surfaces would conform, Hertz does not apply)",
                                 v_["rail_crown_radius"].dump(),
                                 unit_label(Dimension::length, us_)));
                ok = false;
            } else {
                c.wheel_profile_radius = r;
            }
        } else {
            ok = false;
        }
        if (!ok) return std::nullopt;
        return c;
    }

    std::optional<std::string> string_key(const char* key) {
        if (!v_[key].is_string()) {
            error(std::string("/creep/") + key,
                  fmt::format("expected \"manual\" or \"kalker\", got {}", describe(v_[key])));
            return std::nullopt;
        }
        return v_[key].get<std::string>();
    }

    std::optional<double> number(const char* key, Dimension dim, const char* alt = "") {
        const ojson& x = v_[key];
        if (!x.is_number()) {
            error(std::string("/creep/") + key,
                  fmt::format("expected a number [{}]{}, got {}", unit_label(dim, us_), alt,
                              describe(x)));
            return std::nullopt;
        }
        const double d = x.get<double>();
        if (!std::isfinite(d)) {
            error(std::string("/creep/") + key, "value is not finite");
            return std::nullopt;
        }
        return d;
    }

    void missing(const char* key, const std::string& what) {
        error(std::string("/creep/") + key,
              fmt::format("missing: the \"{}\" creep form needs {}", v_["from"].get<std::string>(),
                          what));
    }
    void rule(const char* key, double value, const std::string& r) {
        (void)value;
        error(std::string("/creep/") + key, fmt::format("value {} {}", v_[key].dump(), r));
    }
    void error(const std::string& pointer, const std::string& message) {
        errors_.push_back(pointer_error(file_, pointer, message));
    }

    const ojson& v_;
    const std::string& file_;
    Study& s_;
    std::vector<IoError>& errors_;
    UnitSystem us_;
};

}  // namespace

std::string_view creep_theory_name(CreepForm::Theory theory) {
    return theory == CreepForm::Theory::kalker ? "kalker" : "manual";
}

bool is_creep_form(const ojson& creep) { return creep.is_object() && creep.contains("from"); }

void read_creep_form(const ojson& creep, const std::string& file, Study& study,
                     std::vector<IoError>& errors) {
    CreepFormReader(creep, file, study, errors).read();
}

std::optional<nlohmann::json> creep_form_json(const Study& s) {
    const auto& form = s.creep_form;
    if (!form) return std::nullopt;
    try {
        const CreepCoefficients c = derive_creep(*form, s.vehicle);
        const CreepCoefficients& v = s.vehicle.creep;
        if (!(c.lateral == v.lateral && c.lateral_spin == v.lateral_spin && c.spin == v.spin &&
              c.longitudinal == v.longitudinal))
            return std::nullopt;
    } catch (const InvalidParameter&) {
        return std::nullopt;
    }
    const UnitSystem us = s.unit_system;
    nlohmann::json j = nlohmann::json::object();
    j["from"] = creep_theory_name(form->theory);
    j["wheel_load"] = form->static_wheel_load
                          ? nlohmann::json("static")
                          : json_number(clean_from_si(form->wheel_load, Dimension::force, us));
    j["factor"] = json_number(form->factor);
    if (form->theory == CreepForm::Theory::kalker) {
        const WheelRailContact& w = form->contact;
        j["rail_crown_radius"] = json_number(clean_from_si(w.rail_crown_radius, Dimension::length, us));
        j["wheel_profile_radius"] =
            std::isinf(w.wheel_profile_radius)
                ? nlohmann::json(nullptr)
                : json_number(clean_from_si(w.wheel_profile_radius, Dimension::length, us));
        j["youngs_modulus"] = json_number(clean_from_si(w.youngs_modulus, Dimension::pressure, us));
        j["poisson_ratio"] = json_number(w.poisson_ratio);
    }
    return j;
}

}  // namespace fr9dof::io::detail

namespace fr9dof::io {

namespace {

struct Coef {
    const char* key;
    const char* name;
    Dimension dim;
    double CreepCoefficients::*member;
};
constexpr Coef kCoefs[] = {
    {"f11", "F11 lateral", Dimension::force, &CreepCoefficients::lateral},
    {"f12", "F12 lateral/spin", Dimension::force_length, &CreepCoefficients::lateral_spin},
    {"f22", "F22 spin", Dimension::force_length2, &CreepCoefficients::spin},
    {"f33", "F33 longitudinal", Dimension::force, &CreepCoefficients::longitudinal},
};

std::string from_text(const Study& s) {
    if (!s.creep_form) return "the four numbers of the input (JSON f11..f33 or deck card 15)";
    if (s.creep_form->theory == CreepForm::Theory::manual)
        return "the manual's eqs. 9-12 (33-inch AAR 1/20 wheel, 10-inch rail crown)";
    return "Kalker's linear theory on the Hertz contact ellipse";
}

}  // namespace

/// What the study's creep form gave, recomputed as the reader did: the load on one wheel
/// [N] and, for "kalker", the contact (the car's rolling radius) and Kalker's results.
struct FormOutcome {
    double wheel_load = 0;
    std::optional<WheelRailContact> contact;
    std::optional<KalkerCreep> kalker;
};

std::optional<FormOutcome> form_outcome(const Study& s) {
    if (!s.creep_form) return std::nullopt;
    const CreepForm& f = *s.creep_form;
    FormOutcome o;
    o.wheel_load = creep_form_wheel_load(f, s.vehicle);
    if (f.theory == CreepForm::Theory::kalker) {
        WheelRailContact c = f.contact;
        c.wheel_rolling_radius = s.vehicle.wheel_radius;
        o.contact = c;
        try {
            o.kalker = kalker_creep(c, o.wheel_load, f.factor);
        } catch (const InvalidParameter&) {  // a study changed after reading: no ellipse
            o.kalker.reset();
        }
    }
    return o;
}

std::string creep_text(const Study& s) {
    const UnitSystem u = s.unit_system;
    auto q = [u](double si, Dimension d) {
        return fmt::format("{:.6g} {}", from_si(si, d, u), unit_label(d, u));
    };
    std::string out;
    out += fmt::format("creep coefficients of {} ({} units)\n", s.source.string(), to_string(u));
    out += fmt::format("from: {}\n", from_text(s));
    const double static_load = static_wheel_load(s.vehicle, s.analysis.model.gravity);
    if (const auto o = form_outcome(s)) {
        const CreepForm& c = *s.creep_form;
        out += fmt::format("wheel load P = {}{}\n", q(o->wheel_load, Dimension::force),
                           c.static_wheel_load ? " (static: (4 XMW + 4 XMS + XMC + 2 XMB) g / 8)"
                                               : "");
        out += fmt::format("factor = {}\n", format_number(c.factor));
        if (o->kalker) {
            const auto& k = *o->kalker;
            const auto& w = *o->contact;
            out += "contact:\n";
            out += fmt::format("  wheel rolling radius      = {}\n", q(w.wheel_rolling_radius, Dimension::length));
            out += fmt::format("  wheel profile radius      = {}\n",
                               std::isinf(w.wheel_profile_radius) ? std::string("infinite (cone)")
                                                                  : q(w.wheel_profile_radius, Dimension::length));
            out += fmt::format("  rail crown radius         = {}\n", q(w.rail_crown_radius, Dimension::length));
            out += fmt::format("  Young's modulus E         = {}\n", q(w.youngs_modulus, Dimension::pressure));
            out += fmt::format("  Poisson's ratio           = {}\n", format_number(w.poisson_ratio));
            out += fmt::format("  shear modulus G           = {}\n", q(k.contact.shear_modulus, Dimension::pressure));
            out += fmt::format("  semi-axis a (rolling dir) = {}\n", q(k.contact.a, Dimension::length));
            out += fmt::format("  semi-axis b (lateral)     = {}\n", q(k.contact.b, Dimension::length));
            out += fmt::format("  aspect ratio a/b          = {:.6g}\n", k.contact.a / k.contact.b);
            out += fmt::format("  max pressure p0           = {}\n", q(k.contact.max_pressure, Dimension::pressure));
            out += fmt::format("  Kalker C11 C22 C23 C33    = {:.4g} {:.4g} {:.4g} {:.4g}\n", k.kalker.c11,
                               k.kalker.c22, k.kalker.c23, k.kalker.c33);
        }
    }
    out += "coefficients per wheel:\n";
    const CreepCoefficients* manual = nullptr;
    std::optional<CreepCoefficients> m;
    if (std::isfinite(static_load) && static_load > 0) {
        m = manual_creep_coefficients(static_load, 1.0);
        manual = &*m;
    }
    for (const auto& c : kCoefs) {
        out += fmt::format("  {:<17} = {}", c.name, q(s.vehicle.creep.*c.member, c.dim));
        if (manual)
            out += fmt::format("   ({:.4g} of eqs. 9-12 at the static wheel load)",
                               s.vehicle.creep.*c.member / (*manual).*c.member);
        out += "\n";
    }
    if (manual)
        out += fmt::format("eqs. 9-12 at the static wheel load {}: F11 {}, F12 {}, F22 {}, F33 {}\n",
                           q(static_load, Dimension::force), q(manual->lateral, Dimension::force),
                           q(manual->lateral_spin, Dimension::force_length),
                           q(manual->spin, Dimension::force_length2),
                           q(manual->longitudinal, Dimension::force));
    return out;
}

std::string creep_json(const Study& s) {
    const UnitSystem u = s.unit_system;
    nlohmann::ordered_json j;
    j["file"] = s.source.string();
    j["unit_system"] = std::string(to_string(u));
    const auto o = form_outcome(s);
    j["from"] = s.creep_form ? std::string(detail::creep_theory_name(s.creep_form->theory))
                             : std::string("numbers");
    nlohmann::ordered_json units;
    for (const auto& c : kCoefs) units[c.key] = std::string(unit_label(c.dim, u));
    units["length"] = std::string(unit_label(Dimension::length, u));
    units["force"] = std::string(unit_label(Dimension::force, u));
    units["pressure"] = std::string(unit_label(Dimension::pressure, u));
    j["units"] = units;
    if (o) {
        j["wheel_load"] = from_si(o->wheel_load, Dimension::force, u);
        j["wheel_load_static"] = s.creep_form->static_wheel_load;
        j["factor"] = s.creep_form->factor;
    } else {
        j["wheel_load"] = nullptr;
        j["wheel_load_static"] = nullptr;
        j["factor"] = nullptr;
    }
    for (const auto& c : kCoefs) j[c.key] = from_si(s.vehicle.creep.*c.member, c.dim, u);
    if (o && o->kalker) {
        const auto& k = *o->kalker;
        const auto& w = *o->contact;
        nlohmann::ordered_json ct;
        ct["a"] = from_si(k.contact.a, Dimension::length, u);
        ct["b"] = from_si(k.contact.b, Dimension::length, u);
        ct["aspect_ratio"] = k.contact.a / k.contact.b;
        ct["eccentricity"] = k.contact.eccentricity;
        ct["shear_modulus"] = from_si(k.contact.shear_modulus, Dimension::pressure, u);
        ct["max_pressure"] = from_si(k.contact.max_pressure, Dimension::pressure, u);
        ct["c11"] = k.kalker.c11;
        ct["c22"] = k.kalker.c22;
        ct["c23"] = k.kalker.c23;
        ct["c33"] = k.kalker.c33;
        ct["wheel_rolling_radius"] = from_si(w.wheel_rolling_radius, Dimension::length, u);
        if (std::isinf(w.wheel_profile_radius))
            ct["wheel_profile_radius"] = nullptr;
        else
            ct["wheel_profile_radius"] = from_si(w.wheel_profile_radius, Dimension::length, u);
        ct["rail_crown_radius"] = from_si(w.rail_crown_radius, Dimension::length, u);
        ct["youngs_modulus"] = from_si(w.youngs_modulus, Dimension::pressure, u);
        ct["poisson_ratio"] = w.poisson_ratio;
        j["contact"] = ct;
    } else {
        j["contact"] = nullptr;
    }
    const double static_load = static_wheel_load(s.vehicle, s.analysis.model.gravity);
    if (std::isfinite(static_load) && static_load > 0) {
        const CreepCoefficients m = manual_creep_coefficients(static_load, 1.0);
        nlohmann::ordered_json mj, ratio;
        mj["wheel_load"] = from_si(static_load, Dimension::force, u);
        for (const auto& c : kCoefs) {
            mj[c.key] = from_si(m.*c.member, c.dim, u);
            ratio[c.key] = s.vehicle.creep.*c.member / (m.*c.member);
        }
        mj["ratio"] = ratio;
        j["manual_at_static_wheel_load"] = mj;
    }
    return j.dump(2) + "\n";
}

}  // namespace fr9dof::io
