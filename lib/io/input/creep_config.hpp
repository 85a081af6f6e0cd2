// The "creep" forms of a JSON config (docs/config.md, "Creep coefficients from the contact"):
// private to the I/O library, used by the config reader (config.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/io/error.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io::detail {

/// "manual" | "kalker", as a config names the theory.
std::string_view creep_theory_name(CreepForm::Theory theory);

/// True when a config's "creep" value is a form ({"from": ...}), not the four numbers.
bool is_creep_form(const nlohmann::ordered_json& creep);

/// Reads the form at /creep of the config `file` in the study's unit system; the other
/// parameters of the car (masses, wheelset/rolling_radius) must have been read. Sets
/// study.vehicle.creep and study.creep_form, or appends located errors (FILE: /creep/KEY).
/// When a parameter it needs (a mass, the rolling radius) is not a valid number, it derives
/// nothing and reports nothing: that parameter's own error is reported.
void read_creep_form(const nlohmann::ordered_json& creep, const std::string& file, Study& study,
                     std::vector<IoError>& errors);

/// The study's creep form as a config writes it (in the study's unit system), when the form
/// gives the study's F11..F33 bit for bit (derive_creep on the study's car); nullopt when
/// the study has no form or its coefficients were changed since (write the four numbers).
std::optional<nlohmann::json> creep_form_json(const Study& study);

}  // namespace fr9dof::io::detail
