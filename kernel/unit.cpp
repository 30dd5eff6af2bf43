#include "kernel/unit.hpp"

#include <cmath>

#include <array>
#include <cassert>
#include <string>
#include <utility>

#include "kernel/ascii.hpp"

namespace stillpoint {
namespace {

constexpr double kInch = 0.0254;

constexpr std::array<std::pair<Unit, std::string_view>, 6> kNames{{
    {Unit::m, "m"},
    {Unit::dm, "dm"},
    {Unit::cm, "cm"},
    {Unit::mm, "mm"},
    {Unit::in, "in"},
    {Unit::cmu, "cmu"},
}};

}  // namespace

double metres_per_unit(Unit unit) {
  switch (unit) {
    case Unit::m:
      return 1.0;
    case Unit::dm:
      return 0.1;
    case Unit::cm:
      return 0.01;
    case Unit::mm:
      return 0.001;
    case Unit::in:
      return kInch;
    case Unit::cmu:
      return kInch / 0.45;
  }
  assert(false && "unknown unit");
  return 1.0;
}

std::string_view unit_name(Unit unit) {
  for (const auto& [u, name] : kNames) {
    if (u == unit) {
      return name;
    }
  }
  assert(false && "unknown unit");
  return "?";
}

std::optional<Unit> unit_of_metres(double metres) {
  for (const auto& [u, name] : kNames) {
    if (std::abs(metres - metres_per_unit(u)) <= 1e-6 * metres_per_unit(u)) {
      return u;
    }
  }
  return std::nullopt;
}

std::optional<Unit> parse_unit(std::string_view name) {
  for (const auto& [u, n] : kNames) {
    if (n == name) {
      return u;
    }
  }
  return std::nullopt;
}

std::optional<Unit> parse_declared_unit(std::string_view name) {
  name = trim_blank(name, [](char c) { return c == ' ' || c == '\t'; });
  const std::string lower = ascii_lower(std::string(name));
  if (const std::optional<Unit> u = parse_unit(lower)) {
    return u;
  }
  static constexpr std::array<std::pair<std::string_view, Unit>, 9> kWords{{
      {"metre", Unit::m},
      {"meter", Unit::m},
      {"decimetre", Unit::dm},
      {"decimeter", Unit::dm},
      {"centimetre", Unit::cm},
      {"centimeter", Unit::cm},
      {"millimetre", Unit::mm},
      {"millimeter", Unit::mm},
      {"inch", Unit::in},
  }};
  for (const auto& [word, unit] : kWords) {
    // The word, or its plural ("metres", "inches").
    const std::string_view plural = unit == Unit::in ? "es" : "s";
    if (lower.size() >= word.size() && lower.compare(0, word.size(), word) == 0 &&
        (lower.size() == word.size() ||
         lower.compare(word.size(), std::string::npos, plural) == 0)) {
      return unit;
    }
  }
  return std::nullopt;
}

std::string unit_choices() {
  std::string s;
  for (const auto& [u, n] : kNames) {
    if (!s.empty()) {
      s += '|';
    }
    s += n;
  }
  return s;
}

}  // namespace stillpoint
