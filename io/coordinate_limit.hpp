#pragma once
// The largest coordinate magnitude a take file may hold, in its own units: a million
// kilometres in millimetres. Larger values are taken for malformed input, so that poses and
// the predicates' arithmetic stay far from overflow.

namespace stillpoint {

constexpr double kMaxCoordinate = 1e12;
constexpr const char* kMaxCoordinateText = "1e12 (file units)";

}  // namespace stillpoint
