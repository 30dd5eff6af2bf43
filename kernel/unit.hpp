#pragma once
// Length units of take files. Every tolerance inside stillpoint is physical (m, m/s); a take's
// unit converts file coordinates to metres.

#include <optional>
#include <string>
#include <string_view>

namespace stillpoint {

enum class Unit {
  m,
  dm,
  cm,
  mm,
  in,
  cmu,  // the unit of the CMU BVH conversions: 1/0.45 inch = 0.056444... m
};

// Metres in one unit.
double metres_per_unit(Unit unit);

// The name used on the command line and in reports: "m", "dm", "cm", "mm", "in", "cmu".
std::string_view unit_name(Unit unit);

// The unit of `metres` metres, to a relative 1e-6 (a file's declared scale, stored as float);
// std::nullopt when none is.
std::optional<Unit> unit_of_metres(double metres);

// Inverse of unit_name; std::nullopt for an unknown name.
std::optional<Unit> parse_unit(std::string_view name);

// A unit as a file names it (C3D POINT:UNITS, a TRC header's Units): parse_unit's names, and
// the metric units and the inch spelled out, singular or plural, metre or meter ("MM",
// "Millimeters", "meters", "inches"), blank space around it ignored; std::nullopt otherwise.
std::optional<Unit> parse_declared_unit(std::string_view name);

// "m|dm|cm|mm|in|cmu", for help texts and error messages.
std::string unit_choices();

}  // namespace stillpoint
