#pragma once
// Counts shared by every report: constraints by kind and footprints per foot.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "kernel/constraint.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

struct FootSummary {
  std::string foot;        // the foot's top segment (a name with "foot" or "ankle"), or
                           // "left foot" / "right foot" for markers alone (feet_of)
  std::size_t object = 0;  // its index in Take::objects (the first marker's)
  // Each footprint (a run of frames its parts' world constraints cover): its first and last
  // frame, in frame order.
  std::vector<std::pair<std::size_t, std::size_t>> prints;
  // The objects whose world constraints make its footprints (foot_parts), in take order.
  std::vector<std::size_t> parts;

  std::size_t footprints() const { return prints.size(); }
  // The frames the footprints cover.
  std::size_t frames() const {
    std::size_t n = 0;
    for (const auto& [first, last] : prints) {
      n += last - first + 1;
    }
    return n;
  }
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

// Frames filled in rather than measured (C3D and TRC gaps, Object::filled).
struct GapSummary {
  std::size_t objects = 0;      // objects with a frame filled in
  std::size_t most_frames = 0;  // the most frames filled in for one object
  std::size_t constraints = 0;  // constraints over a frame filled in for their object or reference
};

struct ReportSummary {
  std::size_t rigid = 0;
  std::size_t line = 0;
  std::size_t point = 0;
  std::vector<FootSummary> feet;   // in take order
  std::vector<PropSummary> props;  // in take order
  GapSummary gaps;
};

// Feet are feet_of(take). A footprint is a maximal run of frames covered by world
// constraints on a foot's parts. Props are the
// objects marked prop; `prop_examined_with_holder` (per object, empty: all) says which were
// examined against an object that is no prop.
ReportSummary summarize(const Take& take, const std::vector<Constraint>& constraints,
                        const std::vector<char>& prop_examined_with_holder = {});

// The reports' lines on the take's gaps: "9 of 44 objects filled in on some frames (up to 92
// each)", then "21 constraints span such frames; --split-at-gaps ends constraints there" or,
// with `split_at_gaps`, "constraints end there (split at gaps)". None for a take without gaps.
std::vector<std::string> describe_gaps(const Take& take, const GapSummary& gaps,
                                       bool split_at_gaps);

// Whether `name` names a foot segment (foot, ankle or toe, any case).
bool is_foot_name(const std::string& name);

// The parts of foot `foot` (an object index): it and everything under it (toes); and, for a
// foot named with its side (name_side: "LFOOT_CGM_2.4", "RightFoot", "Foot_L"), the objects without
// parent or children, and no props, of the same subject (the label before a colon) named with that
// side (a prefix: "L", "Right", OpenSim's "R.") and a foot marker or segment of the gait-lab and
// OpenSim marker sets, the first word after the side (up to '.', '_' or '-') one of HEE, HEEL,
// CAL, CALC, TOE, ANK, ANKLE, FMH, VMH, MT1, MT2, MT5, MTH1, MTH5, MIDFOOT, FO, TO (any case),
// or any name with TOE ("LTOES_CGM_2.4O", "R.Toe.Tip"): a C3D or TRC file's markers and model
// segments, which have no hierarchy. In take order.
std::vector<std::size_t> foot_parts(const Take& take, std::size_t foot);

// The side a name gives after its subject ("LFOOT_CGM_2.4", "Daphnee:RHEE", "RightFoot",
// "R.Heel", "l_foot": L or R then a capital, Left or Right in any case, or L or R in any case
// then '.', '_' or '-'; else "Foot_L", "foot.l", "calcn_r": L or R in any case after a final
// '_', '.' or '-'): 'L', 'R', or 0 for none.
char name_side(const std::string& name);

// The feet of a take, without their footprints: the objects whose name contains "foot" or
// "ankle" (any case) and whose parent's does not, but for foot markers without hierarchy
// ("R.Ankle.Lat", "L.Midfoot.Sup": foot_parts), with foot_parts, in take order; then, per
// subject and side for which no such foot has the side in its name, the side's foot markers
// and segments (as foot_parts finds them) as one foot named "left foot" or "right foot"
// (after "subject:" when they have one), its object the first of them: a C3D or TRC file of
// markers only (LHEE, LTOE, LMT5...; OpenSim's R.Heel, R.Toe.Tip...).
std::vector<FootSummary> feet_of(const Take& take);

// Whether object i is `ancestor` or lies under it.
bool is_under(const Take& take, std::size_t i, std::size_t ancestor);

// The world's up direction (a unit axis, with its sign): Take::up when a file gave it;
// otherwise the axis along which the centroid of the objects stands furthest above the foot
// joints on average, and +Y when the take has no feet.
Eigen::Vector3d up_axis(const Take& take);

}  // namespace stillpoint
