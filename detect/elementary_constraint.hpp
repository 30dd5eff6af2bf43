#pragma once
// Elementary constraints: what stays still over one step i -> i+1 (paper §3.1, DESIGN.md §2).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "detect/zone.hpp"
#include "kernel/rigid_transform.hpp"

namespace stillpoint {

enum class ElementaryKind {
  rigid,  // every point of the zone moves less than the step tolerance
  line,   // pitch within tolerance, and the tolerance cylinder around the axis meets the zone
};

struct ElementaryConstraint {
  std::size_t step = 0;  // the displacement from frame `step` to `step + 1`
  ElementaryKind kind = ElementaryKind::rigid;
  // Lines: the screw axis in reference coordinates (it is the same set at both frames of the
  // step): its point nearest the zone centre and its unit direction.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  // Lines: radius of the tolerance cylinder around the axis, the points that moved less than
  // the step tolerance: sqrt(eps^2 - pitch^2) / (2 sin(angle / 2)). File units.
  double radius = 0.0;
  // Lines: sin and cos of half the step's rotation angle (the angle itself, an atan2, is
  // computed when asked: the merge does not need it).
  double half_angle_sine = 0.0;
  double half_angle_cosine = 1.0;
  double pitch = 0.0;  // lines: translation along the axis, file units

  // Lines: the rotation of the step, radians in [0, pi].
  double angle() const;
};

// The elementary constraints of the relative poses `poses` (M_i, object to reference) with
// zone `zone` (object coordinates) and per-step tolerance `step_tolerance` (file units):
// one entry per step that is rigid or a line, in step order; steps with neither are absent.
// Near-identity steps whose axis is unknown (sin(theta/2) < 1e-12) are rigid or nothing,
// never a line.
std::vector<ElementaryConstraint> elementary_constraints(const std::vector<RigidTransform>& poses,
                                                         const Zone& zone, double step_tolerance);

}  // namespace stillpoint
