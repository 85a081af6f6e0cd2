// Shared checks of the fuzz targets: what must hold for every input, good or bad.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "input.hpp"  // lib/io/input: the readers under test

namespace fr9dof::fuzz {

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz invariant broken: %s: %s\n", what, detail.c_str());
    std::abort();
}

/// Messages follow the CLI's style: located, lower-case start, no final period.
inline void check_message(const io::IoError& e) {
    const std::string m = e.what();
    if (m.empty()) fail("empty message", e.where());
    if (std::isupper(static_cast<unsigned char>(m.front())) != 0)
        fail("message starts upper-case", m);
    if (m.back() == '.' && m.size() > 1 && m[m.size() - 2] != '.')
        fail("message ends with a period", m);
    if (e.code() != io::data_error) fail("parse error with a code other than 65", m);
    if (e.where().empty()) fail("message without location", m);
}

/// A loaded study is complete and finite.
inline void check_config(const io::Study& c) {
    for (const auto& leaf : io::parameter_leaves())
        if (!std::isfinite(leaf.get(c))) fail("non-finite parameter accepted", leaf.pointer);
    if (c.speeds.empty() || c.speeds.size() > io::kMaxSpeeds) fail("speeds", "count");
    for (const double v : c.speeds)
        if (!(v > 0) || !std::isfinite(v)) fail("speed accepted", std::to_string(v));
    if (c.f_hz.empty() || c.f_hz.size() > io::kMaxGridPoints) fail("grid", "count");
    for (std::size_t i = 0; i < c.f_hz.size(); ++i)
        if (!(c.f_hz[i] > 0) || !std::isfinite(c.f_hz[i]) ||
            (i > 0 && !(c.f_hz[i] > c.f_hz[i - 1])))
            fail("grid accepted", std::to_string(c.f_hz[i]));
    if (!c.vehicle.problems().empty()) fail("vehicle with problems accepted", c.source.string());
    if (!c.track.problems().empty()) fail("track with problems accepted", c.source.string());
}

/// Two studies hold the same physics: parameters within rel (0 = bit-identical).
inline void check_same(const io::Study& a, const io::Study& b, double rel,
                       const char* what) {
    for (const auto& leaf : io::parameter_leaves()) {
        const double x = leaf.get(a), y = leaf.get(b);
        if (rel == 0 ? x != y : std::abs(x - y) > rel * std::max(std::abs(x), std::abs(y)))
            fail(what, leaf.pointer);
    }
    if (a.speeds.size() != b.speeds.size()) fail(what, "speed count");
    for (std::size_t i = 0; i < a.speeds.size(); ++i)
        if (std::abs(a.speeds[i] - b.speeds[i]) > 1e-9 * a.speeds[i]) fail(what, "speeds");
    if (a.f_hz.size() != b.f_hz.size()) fail(what, "grid size");
    if (a.analysis.model.formulation() != b.analysis.model.formulation()) fail(what, "formulation");
    if (a.label != b.label) fail(what, "label");
}

/// Runs `load`; checks messages of a failure or the config and its round trips on success.
template <typename Load>
void run_one(Load&& load) {
    using io::IoError;
    using io::IoErrors;
    using io::Study;
    io::Study cfg;
    try {
        cfg = load();
    } catch (const io::IoErrors& e) {
        if (e.errors().empty()) fail("io::IoErrors without errors", "");
        for (const auto& err : e.errors()) check_message(err);
        return;
    } catch (const io::IoError& e) {
        check_message(e);
        return;
    }
    check_config(cfg);
    // JSON round trip in the input's unit system: bit-identical parameters.
    const std::string json = io::write_config(cfg);
    io::Study back;
    try {
        back = io::load_study_from_string(json, "roundtrip.json",
                                                        io::InputKind::json);
    } catch (const io::IoErrors& e) {
        fail("JSON written by to_json_config does not load", e.errors().front().located());
    }
    check_same(cfg, back, 0.0, "JSON round trip");
    // The other unit system: the same physics.
    io::Study other = cfg;
    other.unit_system =
        cfg.unit_system == fr9dof::UnitSystem::US ? fr9dof::UnitSystem::SI : fr9dof::UnitSystem::US;
    try {
        back = io::load_study_from_string(
            io::write_config(other), "units.json",
            io::InputKind::json);
    } catch (const io::IoErrors& e) {
        fail("JSON in the other unit system does not load", e.errors().front().located());
    }
    check_same(cfg, back, 1e-12, "unit system round trip");
    // Deck round trip when the study fits in a deck.
    std::string deck;
    try {
        deck = io::write_deck(cfg);
    } catch (const io::IoError&) {
        return;  // a list grid, uneven speeds, corrections, a long label: not a deck
    }
    try {
        back = io::load_study_from_string(deck, "roundtrip.deck",
                                                        io::InputKind::deck);
    } catch (const io::IoErrors& e) {
        fail("deck written by to_deck does not load", e.errors().front().located() + "\n" + deck);
    }
    // A deck's fields hold 17 characters (write_deck): a value whose shortest text is
    // longer (from SI, or a long decimal) is rounded to 11-13 significant digits.
    check_same(cfg, back, 5e-11, "deck round trip");
}

}  // namespace fr9dof::fuzz
