// FR9DOF card decks: the 19 cards of the manual's "Input Formats" (deck_cards.hpp), shared
// by the reader (deck_reader.cpp, parse_deck) and the writer here (write_deck). Always US
// customary units.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "deck_cards.hpp"

namespace fr9dof::io {
namespace detail {
namespace {

template <int I>
double& gam(VehicleParams& p) {
    return p.axles[I].roll_coefficient;
}
template <int I>
double& bdel(VehicleParams& p) {
    return p.axles[I].contact_angle_coefficient;
}
template <int I>
double& delo(VehicleParams& p) {
    return p.axles[I].initial_contact_angle;
}
template <int I>
double& alam(VehicleParams& p) {
    return p.axles[I].conicity;
}
const VehicleRef kGam[4] = {gam<0>, gam<1>, gam<2>, gam<3>};
const VehicleRef kBdel[4] = {bdel<0>, bdel<1>, bdel<2>, bdel<3>};
const VehicleRef kDelo[4] = {delo<0>, delo<1>, delo<2>, delo<3>};
const VehicleRef kAlam[4] = {alam<0>, alam<1>, alam<2>, alam<3>};

#define FR9DOF_V(member) [](VehicleParams& p) -> double& { return p.member; }
#define FR9DOF_T(member) [](TrackPsdParams& t) -> double& { return t.member; }

DeckItem v(const char* symbol, VehicleRef ref) { return {symbol, Slot::vehicle, ref, nullptr}; }
DeckItem t(const char* symbol, TrackRef ref) { return {symbol, Slot::track, nullptr, ref}; }
DeckItem c(const char* symbol, Slot slot) { return {symbol, slot, nullptr, nullptr}; }

}  // namespace

/// The 19 cards; cards 11-14 per axle (the listing's READs) or per coefficient (Table 2).
std::vector<Card> deck_cards(bool per_coefficient) {
    std::vector<Card> cards;
    cards.push_back(
        {1, {c("IVO", Slot::speed_from), c("IVF", Slot::speed_to), c("IDV", Slot::speed_step)}});
    cards.push_back(
        {2, {c("FSTART", Slot::fstart), c("FSTEP", Slot::fstep), c("FSTOP", Slot::fstop)}});
    cards.push_back(
        {3,
         {t("AX", FR9DOF_T(alignment_constant)), t("APHI", FR9DOF_T(crosslevel_constant)),
          t("OMGC", FR9DOF_T(rolloff_frequency)), t("OMGS", FR9DOF_T(crosslevel_rolloff))}});
    cards.push_back({4, {}});
    cards.push_back({5,
                     {v("XMW", FR9DOF_V(wheelset_mass)), v("XIW1", FR9DOF_V(wheelset_axle_inertia)),
                      v("XIW2", FR9DOF_V(wheelset_yaw_inertia))}});
    cards.push_back({6,
                     {v("XMB", FR9DOF_V(bolster_mass)), v("XIB2", FR9DOF_V(bolster_yaw_inertia)),
                      v("XIB3", FR9DOF_V(bolster_roll_inertia))}});
    cards.push_back(
        {7, {v("XMS", FR9DOF_V(sideframe_mass)), v("XIS2", FR9DOF_V(sideframe_yaw_inertia))}});
    cards.push_back({8,
                     {v("XMC", FR9DOF_V(car_body_mass)), v("XIC2", FR9DOF_V(car_body_yaw_inertia)),
                      v("XIC3", FR9DOF_V(car_body_roll_inertia)),
                      v("XIC23", FR9DOF_V(car_body_product_of_inertia))}});
    cards.push_back({9,
                     {v("TL", FR9DOF_V(semi_wheelbase)), v("D", FR9DOF_V(semi_sideframe_spacing)),
                      v("RO", FR9DOF_V(wheel_radius)), v("A", FR9DOF_V(semi_gauge))}});
    cards.push_back({10,
                     {v("HCG", FR9DOF_V(cg_height)), v("CLF", FR9DOF_V(front_truck_distance)),
                      v("CLR", FR9DOF_V(rear_truck_distance))}});
    const std::string digits[4] = {"1", "2", "3", "4"};
    for (int k = 0; k < 4; ++k) {
        Card card{11 + k, {}};
        if (per_coefficient) {
            for (int i = 0; i < 4; ++i) {
                const VehicleRef refs[4] = {kGam[i], kBdel[i], kDelo[i], kAlam[i]};
                const char* names[4] = {"GAM", "BDEL", "DELO", "ALAM1"};
                card.items.push_back({names[k] + digits[i], Slot::vehicle, refs[k], nullptr});
            }
        } else {
            card.items.push_back({"GAM" + digits[k], Slot::vehicle, kGam[k], nullptr});
            card.items.push_back({"BDEL" + digits[k], Slot::vehicle, kBdel[k], nullptr});
            card.items.push_back({"DELO" + digits[k], Slot::vehicle, kDelo[k], nullptr});
            card.items.push_back({"ALAM1" + digits[k], Slot::vehicle, kAlam[k], nullptr});
        }
        cards.push_back(card);
    }
    cards.push_back({15,
                     {v("F11", FR9DOF_V(creep.lateral)), v("F12", FR9DOF_V(creep.lateral_spin)),
                      v("F22", FR9DOF_V(creep.spin)), v("F33", FR9DOF_V(creep.longitudinal))}});
    cards.push_back(
        {16,
         {v("DYF", FR9DOF_V(front.vertical_damping)), v("DXF", FR9DOF_V(front.lateral_damping)),
          v("XKYF", FR9DOF_V(front.vertical_stiffness)),
          v("XKXF", FR9DOF_V(front.lateral_stiffness))}});
    cards.push_back(
        {17,
         {v("DYR", FR9DOF_V(rear.vertical_damping)), v("DXR", FR9DOF_V(rear.lateral_damping)),
          v("XKYR", FR9DOF_V(rear.vertical_stiffness)),
          v("XKXR", FR9DOF_V(rear.lateral_stiffness))}});
    cards.push_back(
        {18,
         {v("DTCPF", FR9DOF_V(front.centerplate_damping)), v("DTWF", FR9DOF_V(front.warp_damping)),
          v("XKTCPF", FR9DOF_V(front.centerplate_stiffness)),
          v("XKTWF", FR9DOF_V(front.warp_stiffness))}});
    cards.push_back(
        {19,
         {v("DTCPR", FR9DOF_V(rear.centerplate_damping)), v("DTWR", FR9DOF_V(rear.warp_damping)),
          v("XKTCPR", FR9DOF_V(rear.centerplate_stiffness)),
          v("XKTWR", FR9DOF_V(rear.warp_stiffness))}});
    return cards;
}

#undef FR9DOF_V
#undef FR9DOF_T

std::string card_title(const Card& card) {
    if (card.items.empty()) return fmt::format("card {} (LABEL)", card.number);
    std::string s = fmt::format("card {} (", card.number);
    for (std::size_t i = 0; i < card.items.size(); ++i) s += (i ? ", " : "") + card.items[i].symbol;
    return s + ")";
}

/// The library leaf of a deck item (by the address of the field), or nullptr for controls.
const ParameterLeaf* leaf_of(const DeckItem& item) {
    static Study probe;
    const double* address = nullptr;
    if (item.slot == Slot::vehicle) address = &item.vref(probe.vehicle);
    if (item.slot == Slot::track) address = &item.tref(probe.track.constants);
    if (address == nullptr) return nullptr;
    for (const auto& l : parameter_leaves())
        if (l.address(probe) == address) return &l;
    return nullptr;
}

std::string item_description(const DeckItem& item) {
    switch (item.slot) {
        case Slot::speed_from:
            return "IVO: initial speed [ft/s]";
        case Slot::speed_to:
            return "IVF: final speed [ft/s]";
        case Slot::speed_step:
            return "IDV: speed increment [ft/s]";
        case Slot::fstart:
            return "FSTART: lowest frequency [Hz]";
        case Slot::fstep:
            return "FSTEP: frequencies per decade";
        case Slot::fstop:
            return "FSTOP: highest frequency [Hz]";
        default:
            break;
    }
    const ParameterLeaf* l = leaf_of(item);
    if (l == nullptr) return item.symbol;
    const std::string_view unit = unit_label(l->dimension, UnitSystem::US);
    return fmt::format("{}: {}{}", item.symbol, l->description,
                       unit.empty() || unit == "-" ? "" : fmt::format(" [{}]", unit));
}

namespace {


/// A value as the text of one deck field: the shortest decimal that reads back to the same
/// double when it fits in kFieldText characters (every value of the sample deck), else
/// rounded to the most significant digits that fit (11 to 13: "-1.23456789012E+6").
std::string field_text(double v) {
    std::string s = format_number(v);
    if (s.size() <= kFieldText) return s;
    for (int p = 12; p >= 0; --p) {
        s = fmt::format("{:.{}E}", v, p);
        // Fortran reads E+6 as E+06: drop the exponent's leading zeros to keep a digit more.
        const std::size_t e = s.find('E');
        std::size_t z = e + 2;
        while (z + 1 < s.size() && s[z] == '0') s.erase(z, 1);
        if (s.size() <= kFieldText) return s;
    }
    return s;
}

/// One card as one line of fixed-width fields: value k right-justified in columns
/// 18k+1 .. 18k+18 (at most 4 values, so columns 1-72 hold them all, as FR9DOF's READ
/// (1,*) reads them), then the card number as a sequence field in columns 73-80.
void write_card(std::string& out, const std::vector<std::string>& fields, int number) {
    std::string line;
    for (const auto& f : fields) line += fmt::format("{:>{}}", f, kDeckField);
    line.resize(kListColumns, ' ');
    line += fmt::format(" CARD{:>3}", number);
    out += line + "\n";
}

}  // namespace

}  // namespace detail

std::string write_deck(const Study& config) {
    using namespace detail;
    const std::string where = config.source.string();
    const UnitSystem us = UnitSystem::US;
    const Formulation formulation = config.analysis.model.formulation();
    const Corrections defaults = Corrections::for_formulation(formulation);
    const Corrections& given = config.analysis.model.corrections;
    bool same_corrections = true;
    for (const auto& c : correction_fields())
        same_corrections = same_corrections && given.*c.member == defaults.*c.member;
    if (!same_corrections)
        throw IoError(data_error, where,
                       "individual corrections cannot be written to a deck: a deck selects only a "
                       "formulation (C FR9DOF-FORMULATION FR9DOF|CORRECTED)");
    if (config.grid.kind != "fr9dof")
        throw IoError(
            data_error, where,
            fmt::format("a \"{}\" frequency grid cannot be written to a deck: card 2 holds "
                        "FR9DOF's grid (FSTART, FSTEP, FSTOP)",
                        config.grid.kind));
    if (config.speeds.empty()) throw IoError(data_error, where, "no speeds to write on card 1");
    std::vector<double> speeds;
    for (const double s : config.speeds) speeds.push_back(clean_from_si(s, Dimension::speed, us));
    double step = 1;
    if (speeds.size() > 1) {
        step = clean_from_si(config.speeds[1] - config.speeds[0], Dimension::speed, us);
        std::vector<double> expanded;
        const auto issues = expand_speed_range(speeds.front(), speeds.back(), step, expanded);
        bool even = issues.empty() && expanded.size() == speeds.size();
        for (std::size_t i = 0; even && i < speeds.size(); ++i)
            even = std::abs(expanded[i] - speeds[i]) <= 1e-9 * std::abs(speeds[i]);
        if (!even)
            throw IoError(data_error, where,
                           "the speeds are not an evenly spaced range: card 1 holds IVO, IVF and "
                           "IDV (from, to, step)");
    }
    const auto label_columns = static_cast<std::size_t>(
        std::count_if(config.label.begin(), config.label.end(),
                      [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
    if (label_columns > kMaxLabelLength ||
        std::any_of(config.label.begin(), config.label.end(),
                    [](unsigned char ch) { return ch < 0x20 || ch == 0x7F; }))
        throw IoError(
            data_error, where,
            fmt::format("the label cannot be written to a deck: card 4 holds one line of "
                        "at most {} characters",
                        kMaxLabelLength));

    auto value_of = [&](const DeckItem& item) {
        const ParameterLeaf* leaf = leaf_of(item);
        return field_text(clean_from_si(leaf->get(config), leaf->dimension, us));
    };
    std::string out;
    const bool per_coefficient = config.deck_axle_layout == "per_coefficient";
    const auto cards = deck_cards(per_coefficient);
    for (const Card& card : cards) {
        std::vector<std::string> fields;
        switch (card.number) {
            case 1:  // FR9DOF's IVO, IVF, IDV are INTEGERs: whole speeds are written as such
                fields = {field_text(speeds.front()), field_text(speeds.back()),
                          field_text(step)};
                break;
            case 2:
                fields = {field_text(config.grid.fstart_hz),
                          field_text(config.grid.points_per_decade),
                          field_text(config.grid.fstop_hz)};
                break;
            case 4: {  // FORMAT(20A4): the whole line is the label, no sequence field
                std::string label = config.label;
                if (!label.empty() && (label[0] == 'C' || label[0] == 'c' || label[0] == '*') &&
                    (label.size() == 1 || is_blank(label[1])))
                    label.insert(label.begin(), ' ');  // not a comment line
                out += label + "\n";
                continue;
            }
            default:
                for (const auto& item : card.items) fields.push_back(value_of(item));
        }
        write_card(out, fields, card.number);
    }
    out += "C\n";
    out += fmt::format("C FR9DOF-FORMULATION {}\n",
                       formulation == Formulation::fr9dof ? "FR9DOF" : "CORRECTED");
    out +=
        fmt::format("C FR9DOF-AXLE-LAYOUT {}\n", per_coefficient ? "PER-COEFFICIENT" : "PER-AXLE");
    out += "C US units (slug, ft, lb, s, rad); cards 11-14 per axle or per coefficient as\n";
    out += "C the directive says. FR9DOF stops reading after card 19: these lines are\n";
    out += "C read by fr9dof only (docs/config.md). Fields of 18 columns; columns 73-80\n";
    out += "C hold the card number. The cards:\n";
    for (const Card& card : cards) {
        std::string symbols;
        for (const auto& item : card.items) symbols += " " + item.symbol;
        out += fmt::format("C {:>4}:{}\n", card.number, card.items.empty() ? " LABEL" : symbols);
    }
    return out;
}

}  // namespace fr9dof::io

