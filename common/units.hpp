// Units: the exact factors to SI, the names a lab writes them by, and the lab's chosen set.
#pragma once

#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"

namespace tl::units {

inline constexpr double kInch = 0.0254;               // m
inline constexpr double kFoot = 0.3048;               // m
inline constexpr double kPound = 4.4482216152605;     // N (pound-force)
inline constexpr double kPoundInch = kPound * kInch;  // N·m
inline constexpr double kPoundFoot = kPound * kFoot;  // N·m
inline constexpr double kSlug = 14.593902937206;      // kg
inline constexpr double kSlugPerCubicFoot = kSlug / (kFoot * kFoot * kFoot);  // kg/m³
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;  // rad per degree
inline constexpr double kGravity = 9.80665;           // m/s², standard gravity
inline constexpr double kKnot = 1852.0 / 3600.0;      // m/s: one nautical mile an hour

// What a unit measures. Storage is SI (m/s, N, N·m, m); these are what people read and write.
enum class Quantity { Speed, Force, Moment, Length };

// A unit as shown ("ft/s", "lbf·in") and the size of one of it in SI.
struct Unit {
  std::string name;
  double to_si = 1.0;

  double from_si(double si) const { return si / to_si; }
  double in_si(double value) const { return value * to_si; }
  bool operator==(const Unit&) const = default;
};

namespace detail {

struct Spelling {
  Quantity quantity;
  std::string_view written;    // as a person may type it
  std::string_view canonical;  // as it is shown
  double to_si;
};

// Every unit the program reads, with the spellings a keyboard allows ("N*m", "N m" for N·m;
// "lb" as the thesis writes pound-force); a unit is shown by its canonical spelling.
inline constexpr std::array<Spelling, 29> kSpellings = {{
    {Quantity::Speed, "ft/s", "ft/s", kFoot},
    {Quantity::Speed, "m/s", "m/s", 1.0},
    {Quantity::Speed, "kn", "kn", kKnot},
    {Quantity::Speed, "in/s", "in/s", kInch},
    {Quantity::Force, "N", "N", 1.0},
    {Quantity::Force, "lbf", "lbf", kPound},
    {Quantity::Force, "lb", "lbf", kPound},
    {Quantity::Moment, "N·m", "N·m", 1.0},
    {Quantity::Moment, "N*m", "N·m", 1.0},
    {Quantity::Moment, "N m", "N·m", 1.0},
    {Quantity::Moment, "N.m", "N·m", 1.0},
    {Quantity::Moment, "Nm", "N·m", 1.0},
    {Quantity::Moment, "lbf·in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lbf*in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lbf in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lb·in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lb*in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lb in", "lbf·in", kPoundInch},
    {Quantity::Moment, "lbf·ft", "lbf·ft", kPoundFoot},
    {Quantity::Moment, "lbf*ft", "lbf·ft", kPoundFoot},
    {Quantity::Moment, "lbf ft", "lbf·ft", kPoundFoot},
    {Quantity::Moment, "lb·ft", "lbf·ft", kPoundFoot},
    {Quantity::Moment, "lb*ft", "lbf·ft", kPoundFoot},
    {Quantity::Moment, "lb ft", "lbf·ft", kPoundFoot},
    {Quantity::Length, "m", "m", 1.0},
    {Quantity::Length, "in", "in", kInch},
    {Quantity::Length, "ft", "ft", kFoot},
    {Quantity::Length, "mm", "mm", 1e-3},
    {Quantity::Length, "cm", "cm", 1e-2},
}};

}  // namespace detail

// The unit a name stands for, or nothing when it is not a unit of that quantity.
inline std::optional<Unit> find_unit(Quantity q, std::string_view name) {
  for (const auto& s : detail::kSpellings)
    if (s.quantity == q && s.written == name) return Unit{std::string(s.canonical), s.to_si};
  return std::nullopt;
}

inline const char* quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Speed:
      return "speed";
    case Quantity::Force:
      return "force";
    case Quantity::Moment:
      return "moment";
    case Quantity::Length:
      return "length";
  }
  return "";
}

// "ft/s, m/s, kn or in/s": the canonical names of a quantity's units, for help and errors.
inline std::string accepted_units(Quantity q) {
  std::vector<std::string_view> names;
  for (const auto& s : detail::kSpellings)
    if (s.quantity == q && s.written == s.canonical) names.push_back(s.canonical);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out.append(i + 1 == names.size() ? " or " : ", ");
    out.append(names[i]);
  }
  return out;
}

// The unit of `name`, or an InputError naming the file, line and field and every accepted name.
inline Unit parse_unit(Quantity q, std::string_view name, const std::string& file, int line,
                       const std::string& field) {
  if (auto u = find_unit(q, name)) return *u;
  std::string what = "unknown ";
  what.append(quantity_name(q)).append(" unit '").append(name).append("' (expected ");
  what.append(accepted_units(q)).append(")");
  throw InputError(file, line, field, what);
}

// Length of one named unit in metres: "m", "ft", "in" (also "mm", "cm").
inline std::optional<double> length_unit(std::string_view name) {
  if (auto u = find_unit(Quantity::Length, name)) return u->to_si;
  return std::nullopt;
}

// The units a lab reads and writes: chosen once in the rig file (speed_unit, force_unit,
// moment_unit, length_unit), overridden per command. Defaults are the thesis's tunnel.
struct LabUnits {
  Unit speed = *find_unit(Quantity::Speed, "ft/s");
  Unit force = *find_unit(Quantity::Force, "lbf");
  Unit moment = *find_unit(Quantity::Moment, "lbf·in");
  Unit length = *find_unit(Quantity::Length, "in");

  const Unit& of(Quantity q) const {
    switch (q) {
      case Quantity::Speed:
        return speed;
      case Quantity::Force:
        return force;
      case Quantity::Moment:
        return moment;
      case Quantity::Length:
        break;
    }
    return length;
  }
  Unit& of(Quantity q) { return const_cast<Unit&>(static_cast<const LabUnits&>(*this).of(q)); }
  // The unit of a six-component load's component i (Fx, Fy, Fz, then Mx, My, Mz).
  const Unit& load_component(int i) const { return i < 3 ? force : moment; }
  bool operator==(const LabUnits&) const = default;
};

// The moment unit a lab means when it names only its force: N·m for N, lbf·in for lbf (the
// thesis's balance).
inline Unit moment_of(const Unit& force) {
  return *find_unit(Quantity::Moment, force.name == "N" ? "N·m" : "lbf·in");
}

// Which force and length a moment unit is the product of ("lbf·in" → lbf, in): a calibration
// file writes its moments as force·length.
struct MomentParts {
  std::string force, length;
};
inline std::optional<MomentParts> moment_parts(const Unit& moment) {
  const std::string& n = moment.name;
  const auto dot = n.find("·");
  if (dot == std::string::npos) return std::nullopt;
  return MomentParts{n.substr(0, dot), n.substr(dot + std::string("·").size())};
}

}  // namespace tl::units
