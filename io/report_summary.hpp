#pragma once
// Counts shared by every report: constraints by kind and footprints per foot.

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/constraint.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct FootSummary {
  std::string foot;            // the foot's top segment (a name with "foot" or "ankle")
  std::size_t object = 0;      // its index in Take::objects
  std::size_t footprints = 0;  // groups of overlapping world constraints on its segments
  std::size_t frames = 0;      // frames covered by them
};

struct PropSummary {
  std::string prop;
  std::size_t object = 0;  // its index in Take::objects
  // Frames no constraint against the world covers: the prop moves (or creeps).
  std::size_t moving_frames = 0;
  // Of those, the frames covered by a constraint between the prop and an object that is no
  // prop (a hand holding it, either way round); false when no such pair was examined.
  std::size_t held_frames = 0;
  bool held_examined = true;
};

struct ReportSummary {
  std::size_t rigid = 0;
  std::size_t line = 0;
  std::size_t point = 0;
  std::vector<FootSummary> feet;   // in take order
  std::vector<PropSummary> props;  // in take order
};

// Feet are the objects whose name contains "foot" or "ankle" (any case) and whose parent's
// does not; a foot's segments are it and everything under it (toes). A footprint is a
// maximal run of frames covered by world constraints on those segments. Props are the
// objects marked prop; `prop_examined_with_holder` (per object, empty: all) says which were
// examined against an object that is no prop.
ReportSummary summarize(const Take& take, const std::vector<Constraint>& constraints,
                        const std::vector<char>& prop_examined_with_holder = {});

// Whether `name` names a foot segment (foot, ankle or toe, any case).
bool is_foot_name(const std::string& name);

// Whether object i is `ancestor` or lies under it.
bool is_under(const Take& take, std::size_t i, std::size_t ancestor);

// The world's up direction (a unit axis, with its sign): Take::up when a file gave it;
// otherwise the axis along which the centroid of the objects stands furthest above the foot
// joints on average, and +Y when the take has no feet.
Eigen::Vector3d up_axis(const Take& take);

}  // namespace stillpoint
