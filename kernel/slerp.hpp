#pragma once
// Spherical linear interpolation of rotations, for poses between measured frames (C3D gaps,
// glTF keys that skip frames).
//
// Hand-written rather than Eigen's Quaternion::slerp, which calls acos and sin: glibc picks
// their code by CPU at run time, so interpolated poses could differ in their last bits between
// machines. Here the angle comes from a series in plain arithmetic and the sines from
// sincos_degrees, so the result is the same bits on every x86-64 CPU; it agrees with Eigen's
// to 1e-14 radians (tested).

#include <Eigen/Geometry>

namespace stillpoint {

// The rotation a fraction t in [0, 1] of the way from q0 to q1 along the shorter arc, at
// constant angular speed; a unit quaternion. q0 and q1 must be unit quaternions; q1 and -q1
// give the same result.
Eigen::Quaterniond slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double t);

// The angle in degrees, in [0, 90], whose tangent is y / x, for y, x >= 0 not both zero;
// within 1e-15 relative.
double first_quadrant_atan_degrees(double y, double x);

}  // namespace stillpoint
