#include "io/bvh_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "kernel/axis_rotation.hpp"
#include "kernel/parallel_for.hpp"
#include "kernel/sincos_degrees.hpp"

namespace stillpoint {
namespace {

// bvh_local_transform with the sine and cosine of channel value k from sincos_of(k).
// A zero angle is the identity, and is skipped: exactly the same matrix (but for the sign of
// a zero); 23 % of the bundled CMU take's channel values are exactly zero.
template <class SinCosOf>
RigidTransform local_transform(const BvhJoint& joint, const double* values,
                               const SinCosOf& sincos_of) {
  RigidTransform t;
  t.translation = joint.offset;
  for (std::size_t k = 0; k < joint.channels.size(); ++k) {
    const std::size_t channel = joint.first_channel + k;
    const double v = values[channel];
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
          rotate_about_axis(t.rotation, 0, sincos_of(channel));
        }
        break;
      case BvhChannel::Yrotation:
        if (v != 0.0) {
          rotate_about_axis(t.rotation, 1, sincos_of(channel));
        }
        break;
      case BvhChannel::Zrotation:
        if (v != 0.0) {
          rotate_about_axis(t.rotation, 2, sincos_of(channel));
        }
        break;
    }
  }
  return t;
}

}  // namespace

RigidTransform bvh_local_transform(const BvhJoint& joint, const double* values) {
  return local_transform(joint, values,
                         [values](std::size_t channel) { return sincos_degrees(values[channel]); });
}

std::vector<Object> bvh_objects(const BvhFile& file, std::size_t file_index, std::size_t threads) {
  // A thread to start per 25 000 joint-frames (posing and allocating the poses), a worker
  // already started woken per 8 000 (the bvh_parser's thresholds say why).
  constexpr std::size_t kMinJointFrames = 25000;
  constexpr std::size_t kMinJointFramesWoken = 8000;
  const std::size_t n = file.joints.size();
  std::vector<Object> objects(n);
  for (std::size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = file.joints[j];
    Object& o = objects[j];
    o.name = joint.name;
    o.parent = joint.parent;
    o.file = file_index;
    o.fixed_offset = std::none_of(joint.channels.begin(), joint.channels.end(), is_position);
    for (const Eigen::Vector3d& e : joint.end_sites) {
      o.zone.push_back(e);
    }
    if (joint.parent) {
      o.zone_point_in_parent = objects[*joint.parent].zone.size();
      objects[*joint.parent].zone.push_back(joint.offset);
    }
  }
  mark_props(objects);
  // The poses' memory (96 bytes per joint-frame, most of a take's) is first touched, and
  // zeroed by the kernel, on every thread rather than serially on this one.
  const std::size_t workers =
      thread_count(threads, n * file.frames, kMinJointFrames, kMinJointFramesWoken);
  parallel_for(n, workers, [&](std::size_t j) { objects[j].world.resize(file.frames); });
  // Frames are independent: blocks of them in parallel, several per thread (a thread that
  // starts late takes fewer). Joints are in depth-first order, so a parent's pose is ready
  // before its children's.
  constexpr std::size_t kBlocksPerThread = 8;
  const std::size_t blocks = workers > 1 ? std::min(file.frames, kBlocksPerThread * workers) : 1;
  parallel_for(blocks, workers, [&](std::size_t b) {
    const std::size_t first = file.frames * b / blocks;
    const std::size_t last = file.frames * (b + 1) / blocks;
    // The sines and cosines of a whole frame's values at once (sincos_degrees' batch form,
    // the same bits as one at a time); position channels' are computed and not used.
    std::vector<double> sines(file.channel_count), cosines(file.channel_count);
    const auto sincos_of = [&](std::size_t channel) {
      return SinCos{sines[channel], cosines[channel]};
    };
    for (std::size_t f = first; f < last; ++f) {
      const double* values = file.frame(f);
      sincos_degrees(values, file.channel_count, sines.data(), cosines.data());
      for (std::size_t j = 0; j < n; ++j) {
        const RigidTransform local = local_transform(file.joints[j], values, sincos_of);
        const auto parent = file.joints[j].parent;
        objects[j].world[f] = parent ? objects[*parent].world[f] * local : local;
      }
    }
  });
  return objects;
}

}  // namespace stillpoint
