#include "detect/elementary_constraint.hpp"

#include <algorithm>
#include <cmath>

#include "detect/relative_motion.hpp"
#include "kernel/exact_predicates.hpp"
#include "kernel/screw.hpp"

namespace stillpoint {
namespace {

// Whether the tolerance cylinder of radius r around the line (a, u), in reference
// coordinates, meets the zone placed by `m`: some point of the zone moved less than the step
// tolerance.
bool cylinder_meets_zone(const Eigen::Vector3d& a, const Eigen::Vector3d& u, double r,
                         const Zone& zone, const RigidTransform& m) {
  const Eigen::Vector3d origin = m.apply(zone.points[0]);
  if (zone.points.size() == 1) {
    return point_line_within(origin, a, u, zone.radius + r);
  }
  for (std::size_t k = 1; k < zone.points.size(); ++k) {
    if (line_segment_within(a, u, origin, m.apply(zone.points[k]), zone.radius + r)) {
      return true;
    }
  }
  return false;
}

}  // namespace

double ElementaryConstraint::angle() const {
  return angle_from_half(half_angle_sine, half_angle_cosine);
}

std::vector<ElementaryConstraint> elementary_constraints(const std::vector<RigidTransform>& poses,
                                                         const Zone& zone, double step_tolerance) {
  std::vector<ElementaryConstraint> out;
  out.reserve(poses.size());
  const double eps = step_tolerance;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const RigidTransform& m0 = poses[i];
    const RigidTransform& m1 = poses[i + 1];
    // sin^2(theta/2) = (3 - trace(R1 R0^T)) / 4, and trace(R1 R0^T) is the Frobenius product.
    const double trace = m1.rotation.cwiseProduct(m0.rotation).sum();
    const double sin_half = 0.5 * std::sqrt(std::max(0.0, 3.0 - trace));
    // Rigid: every zone point q, widened by the zone radius, moves |D(q)| + 2 r sin(theta/2)
    // at most, with D(q) = M_{i+1} q - M_i q.
    const double rho = 2.0 * zone.radius * sin_half;
    bool rigid = true;
    for (const Eigen::Vector3d& q : zone.points) {
      if (!norm_plus_within(m1.apply(q) - m0.apply(q), rho, eps)) {
        rigid = false;
        break;
      }
    }
    ElementaryConstraint e;
    e.step = i;
    if (rigid) {
      e.kind = ElementaryKind::rigid;
      out.push_back(e);
      continue;
    }
    const RigidTransform t = step_displacement(m0, m1);
    // Pitch test first, without square roots: below 120 degrees the skew part of R is
    // 2 sin(theta) u, so |pitch| <= eps is |skew . t| <= eps |skew|.
    const Eigen::Matrix3d& r = t.rotation;
    const bool skew_axis = r.trace() > 0.0;  // cos(theta) > -1/2, as in screw_axis
    if (skew_axis) {
      const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
      if (!projection_within(skew, t.translation, eps)) {
        continue;
      }
    }
    const Screw s = screw_axis(t);
    e.pitch = s.pitch;
    if (!s.axis_defined || (!skew_axis && !(std::abs(s.pitch) <= eps))) {
      continue;
    }
    const Eigen::Vector3d axis_point = screw_axis_point(s, t, m0.apply(zone.centre));
    const double radius =
        std::sqrt(std::max(0.0, eps * eps - s.pitch * s.pitch)) / (2.0 * s.half_angle_sine);
    if (!cylinder_meets_zone(axis_point, s.axis, radius, zone, m0)) {
      continue;
    }
    e.kind = ElementaryKind::line;
    e.half_angle_sine = s.half_angle_sine;
    e.half_angle_cosine = s.half_angle_cosine;
    e.point = axis_point;
    e.direction = s.axis;
    e.radius = radius;
    out.push_back(e);
  }
  return out;
}

}  // namespace stillpoint
