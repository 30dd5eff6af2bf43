#include "kernel/screw.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace stillpoint {

double angle_from_half(double half_sine, double half_cosine) {
  return 2.0 * std::atan2(half_sine, half_cosine);
}

double Screw::angle() const {
  return angle_from_half(half_angle_sine, half_angle_cosine);
}

Screw decompose_screw(const RigidTransform& motion, const Eigen::Vector3d& centre) {
  Screw s = screw_axis(motion);
  if (s.axis_defined) {
    s.point = screw_axis_point(s, motion, centre);
  }
  return s;
}

Screw screw_axis(const RigidTransform& motion) {
  Screw s;
  const Eigen::Matrix3d& r = motion.rotation;
  const double trace = r.trace();
  // Below 120 degrees (trace > 0) the skew part, 2 sin(theta) u, gives the axis accurately
  // (also near theta = 0); beyond, the unit quaternion does (near theta = pi the skew part
  // vanishes).
  if (trace > 0.0) {
    const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    const double sin_angle = 0.5 * skew.norm();
    s.half_angle_cosine = std::sqrt(0.25 * (1.0 + trace));
    s.half_angle_sine = sin_angle / (2.0 * s.half_angle_cosine);
    if (s.half_angle_sine >= 1e-12) {
      s.axis = skew / (2.0 * sin_angle);
    }
  } else {
    Eigen::Quaterniond q(r);
    q.normalize();
    if (q.w() < 0.0) {
      q.coeffs() = -q.coeffs();
    }
    s.half_angle_sine = q.vec().norm();
    s.half_angle_cosine = q.w();
    s.axis = q.vec() / s.half_angle_sine;
  }
  const Eigen::Vector3d& t = motion.translation;
  if (s.half_angle_sine < 1e-12) {
    s.axis = Eigen::Vector3d::Zero();
    s.pitch = t.norm();
    return s;
  }
  s.axis_defined = true;
  s.pitch = s.axis.dot(t);
  return s;
}

Eigen::Vector3d screw_axis_point(const Screw& s, const RigidTransform& motion,
                                 const Eigen::Vector3d& centre) {
  // The axis point c0 perpendicular to u solves (I - R) c0 = t_perp; on the plane normal to
  // u, (I - R^T)(I - R) = (2 - 2 cos theta) I = 4 sin^2(theta/2) I.
  const Eigen::Vector3d t_perp = motion.translation - s.pitch * s.axis;
  const double four_sin2 = 4.0 * s.half_angle_sine * s.half_angle_sine;
  const Eigen::Vector3d c0 = (t_perp - motion.rotation.transpose() * t_perp) / four_sin2;
  return c0 + s.axis.dot(centre - c0) * s.axis;
}

}  // namespace stillpoint
