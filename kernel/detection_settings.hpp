#pragma once
// Every setting that influences detection. Tolerances are physical: they are converted to
// the take's unit and frame time, so results do not depend on either.

#include <string>
#include <utility>
#include <vector>

namespace stillpoint {

struct DetectionSettings {
  // Per-step tolerance (paper §3.1): a point is stationary over one step i -> i+1 when it
  // moves less than speed_tolerance * frame_time. m/s, default 0.25 (docs/tolerances.md).
  double speed_tolerance = 0.25;
  // Raise the per-step tolerance of a pair to its measured frame-to-frame jitter when that is
  // larger (detect/noise_floor.hpp). Default true.
  bool adapt_to_noise = true;
  // Positional tolerance over a constraint's life (paper §3.2): the constrained geometry may
  // move at most this far from its fitted position on any frame of the interval. m, default
  // 0.015.
  double drift_tolerance = 0.015;
  // A constraint's geometry may not slide steadily faster than this (least-squares slope of
  // each witness's position over the interval): slow slides and screws fit within any drift
  // tolerance for a while, but they are not still. m/s, default 0.1.
  double creep_speed = 0.1;
  // Shortest constraint reported, as end - start frames over fps; half of it for a constraint
  // that touches the first or last frame (the take may have cut it short). s, default 0.15.
  double min_duration = 0.15;
  // Radius by which a segment's zone of interest (joint to children and End Sites) is
  // inflated, enough to hold the heel and the ball of the foot. m, default 0.1.
  double zone_radius = 0.1;
  // Radius of the zone of a prop, around its extent (End Sites). m, default 0.1.
  double prop_radius = 0.1;
  // Zone radius for named objects, overriding zone_radius / prop_radius. m.
  std::vector<std::pair<std::string, double>> zone_radii;
  // References: "world", object names, or "all" (every object against every other, each
  // unordered pair once). Empty means the default: world and every prop.
  std::vector<std::string> references;
  // Objects to examine; empty means every object.
  std::vector<std::string> objects;
  // Also list the constraints between objects that follow from others, which the minimal
  // set leaves out and counts: through the world (merge/world_implication.hpp) and along a
  // skeleton (merge/skeleton_implication.hpp). Default false.
  bool keep_implied = false;
  // Sweep each pair's frames backward as well as forward and keep the windows of both
  // (merge/reduction.hpp): the constraints then do not depend on the direction of time (the
  // take played backward gives the same ones, mirrored, but for rounding), at 1.2 to 1.7 times
  // the detection time and with more constraints where two windows of one stillness differ.
  // Default false (docs/detection.md, "Direction of time").
  bool both_directions = false;
  // End constraints at frames filled in rather than measured (C3D and TRC gaps, Object::filled)
  // for either object of a pair: no step touching such a frame is an elementary constraint, so
  // a constraint holds on measured frames only, and one that a gap cuts, like one the take's
  // first or last frame cuts, needs half of min_duration. Default false: gaps are interpolated
  // and each constraint says how many of its frames were (interpolated_frames).
  bool split_at_gaps = false;

  // Throws std::invalid_argument naming the first setting out of range.
  void validate() const;
};

}  // namespace stillpoint
