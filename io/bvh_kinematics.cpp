#include "io/bvh_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "kernel/parallel_for.hpp"

namespace stillpoint {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// r = r * (rotation about coordinate axis `axis` by `deg` degrees). Only the two columns
// the rotation mixes change: the full 3x3 product's other terms are exact zeros and ones.
void rotate_about_axis(Eigen::Matrix3d& r, int axis, double deg) {
  const double a = deg * kDegree;
  const double c = std::cos(a);
  const double s = std::sin(a);
  // Rx mixes columns (1, 2), Ry (2, 0), Rz (0, 1): column i' = c i + s j, j' = c j - s i.
  const int i = axis == 0 ? 1 : axis == 1 ? 2 : 0;
  const int j = axis == 0 ? 2 : axis == 1 ? 0 : 1;
  const Eigen::Vector3d ci = r.col(i);
  const Eigen::Vector3d cj = r.col(j);
  r.col(i) = c * ci + s * cj;
  r.col(j) = c * cj - s * ci;
}

}  // namespace

// A zero angle is the identity, and is skipped: exactly the same matrix (but for the sign of
// a zero); 23 % of the bundled CMU take's channel values are exactly zero.
RigidTransform bvh_local_transform(const BvhJoint& joint, const double* values) {
  RigidTransform t;
  t.translation = joint.offset;
  for (std::size_t k = 0; k < joint.channels.size(); ++k) {
    const double v = values[joint.first_channel + k];
    switch (joint.channels[k]) {
      case BvhChannel::Xposition:
        t.translation.x() = v;
        break;
      case BvhChannel::Yposition:
        t.translation.y() = v;
        break;
      case BvhChannel::Zposition:
        t.translation.z() = v;
        break;
      case BvhChannel::Xrotation:
        if (v != 0.0) {
          rotate_about_axis(t.rotation, 0, v);
        }
        break;
      case BvhChannel::Yrotation:
        if (v != 0.0) {
          rotate_about_axis(t.rotation, 1, v);
        }
        break;
      case BvhChannel::Zrotation:
        if (v != 0.0) {
          rotate_about_axis(t.rotation, 2, v);
        }
        break;
    }
  }
  return t;
}

std::vector<Object> bvh_objects(const BvhFile& file, std::size_t file_index, std::size_t threads) {
  const std::size_t n = file.joints.size();
  std::vector<Object> objects(n);
  for (std::size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = file.joints[j];
    Object& o = objects[j];
    o.name = joint.name;
    o.parent = joint.parent;
    o.file = file_index;
    o.world.resize(file.frames);
    o.fixed_offset = std::none_of(joint.channels.begin(), joint.channels.end(), [](BvhChannel c) {
      return c == BvhChannel::Xposition || c == BvhChannel::Yposition || c == BvhChannel::Zposition;
    });
    for (const Eigen::Vector3d& e : joint.end_sites) {
      o.zone.push_back(e);
    }
    if (joint.parent) {
      objects[*joint.parent].zone.push_back(joint.offset);
    }
  }
  mark_props(objects);
  // Frames are independent: blocks of them in parallel, several per thread (a thread that
  // starts late takes fewer). Joints are in depth-first order, so a parent's pose is ready
  // before its children's. A thread per 25 000 joint-frames.
  constexpr std::size_t kMinJointFrames = 25000;
  constexpr std::size_t kBlocksPerThread = 8;
  const std::size_t workers = thread_count(threads, n * file.frames, kMinJointFrames);
  const std::size_t blocks = workers > 1 ? std::min(file.frames, kBlocksPerThread * workers) : 1;
  parallel_for(blocks, workers, [&](std::size_t b) {
    const std::size_t first = file.frames * b / blocks;
    const std::size_t last = file.frames * (b + 1) / blocks;
    for (std::size_t f = first; f < last; ++f) {
      const double* values = file.frame(f);
      for (std::size_t j = 0; j < n; ++j) {
        const RigidTransform local = bvh_local_transform(file.joints[j], values);
        const auto parent = file.joints[j].parent;
        objects[j].world[f] = parent ? objects[*parent].world[f] * local : local;
      }
    }
  });
  return objects;
}

}  // namespace stillpoint
