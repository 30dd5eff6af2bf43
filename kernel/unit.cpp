#include "kernel/unit.hpp"

#include <cmath>

#include <array>
#include <cassert>
#include <string>
#include <utility>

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
  while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) {
    name.remove_prefix(1);
  }
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) {
    name.remove_suffix(1);
  }
  std::string lower(name);
  for (char& c : lower) {
    c = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  }
  if (const std::optional<Unit> u = parse_unit(lower)) {
    return u;
  }
  static constexpr std::array<std::pair<std::string_view, Unit>, 5> kWords{{
      {"metre", Unit::m},
      {"decimetre", Unit::dm},
      {"centimetre", Unit::cm},
      {"millimetre", Unit::mm},
      {"inch", Unit::in},
  }};
  for (const auto& [word, unit] : kWords) {
    std::string meter(word);
    if (meter.size() > 4 && meter.compare(meter.size() - 2, 2, "re") == 0) {
      meter.replace(meter.size() - 2, 2, "er");
    }
    for (const std::string& w : {std::string(word), meter}) {
      if (lower == w || lower == w + "s" || lower == w + "es") {
        return unit;
      }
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
