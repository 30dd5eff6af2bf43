#pragma once
// Products with rotations about a coordinate axis, as motion files compose Euler angles.

#include <Eigen/Core>

#include "kernel/sincos_degrees.hpp"

namespace stillpoint {

// r = r * (rotation about coordinate axis `axis`, 0 x, 1 y, 2 z, by an angle of sine s and
// cosine c). Only the two columns the rotation mixes change: the full 3x3 product's other
// terms are exact zeros and ones.
inline void rotate_about_axis(Eigen::Matrix3d& r, int axis, SinCos sc) {
  // Rx mixes columns (1, 2), Ry (2, 0), Rz (0, 1): column i' = c i + s j, j' = c j - s i.
  const int i = axis == 0 ? 1 : axis == 1 ? 2 : 0;
  const int j = axis == 0 ? 2 : axis == 1 ? 0 : 1;
  const Eigen::Vector3d ci = r.col(i);
  const Eigen::Vector3d cj = r.col(j);
  r.col(i) = sc.cos * ci + sc.sin * cj;
  r.col(j) = sc.cos * cj - sc.sin * ci;
}

}  // namespace stillpoint
