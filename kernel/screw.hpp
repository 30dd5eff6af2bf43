#pragma once
// Screw decomposition of a rigid displacement (Chasles): a rotation by `angle` about the line
// through `point` with direction `axis`, combined with a translation `pitch` along it.
// Implements the per-step analysis of paper §3.1 / DESIGN.md §2.

#include <Eigen/Core>

#include "kernel/rigid_transform.hpp"

namespace stillpoint {

struct Screw {
  // Unit direction of the axis. Only meaningful when axis_defined; otherwise (theta too small
  // for the axis to be known, including the identity and pure translations) it is zero.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  // The point of the axis nearest the `centre` given to decompose_screw (when axis_defined).
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double pitch = 0.0;            // translation along the axis, u . t (file units); |t| if undefined
  double half_angle_sine = 0.0;  // sin(theta / 2), theta in [0, pi], without cancellation
  double half_angle_cosine = 1.0;  // cos(theta / 2)

  // theta in [0, pi], radians.
  double angle() const;
  bool axis_defined = false;
};

// The angle theta in [0, pi] whose half has this sine and cosine (both >= 0), radians.
double angle_from_half(double half_sine, double half_cosine);

// Decomposes x -> R x + t. Below 120 degrees the axis and sin(theta/2) come from the skew part
// of R, accurate near theta = 0; above, from the unit quaternion, accurate near theta = pi. The
// axis is undefined when sin(theta/2) < 1e-12. At theta = pi the axis sign is arbitrary (the line
// is not).
Screw decompose_screw(const RigidTransform& motion, const Eigen::Vector3d& centre);

// decompose_screw without the axis point (left zero): angle, axis and pitch only.
Screw screw_axis(const RigidTransform& motion);

// The point of the axis of s (from screw_axis(motion), axis_defined) nearest `centre`.
Eigen::Vector3d screw_axis_point(const Screw& s, const RigidTransform& motion,
                                 const Eigen::Vector3d& centre);

}  // namespace stillpoint
