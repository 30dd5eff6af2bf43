#include "io/acclaim_objects.hpp"

#include <cassert>

#include "kernel/axis_rotation.hpp"
#include "kernel/sincos_degrees.hpp"

namespace stillpoint {
namespace {

// The rotation of angles (degrees) about `axes`, the first applied first:
// R(axes[n-1]) ... R(axes[0]). A zero angle is skipped (the identity).
template <class Axis>
Eigen::Matrix3d ordered_rotation(std::size_t n, const Axis& axis, const double* degrees) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::size_t k = n; k-- > 0;) {
    if (degrees[k] != 0.0) {
      rotate_about_axis(r, axis(k), sincos_degrees(degrees[k]));
    }
  }
  return r;
}

Eigen::Matrix3d axis_frame(const std::array<double, 3>& angles, const std::array<int, 3>& order) {
  return ordered_rotation(
      3, [&](std::size_t k) { return order[k]; }, angles.data());
}

}  // namespace

std::vector<Object> acclaim_objects(const AsfSkeleton& skeleton, const AmcMotion& motion,
                                    std::size_t file_index) {
  const std::size_t n = skeleton.bones.size() + 1;
  std::vector<Object> objects(n);
  objects[0].name = "root";
  objects[0].file = file_index;
  std::vector<Eigen::Matrix3d> c(n), ct(n);
  c[0] = axis_frame(skeleton.root_orientation, skeleton.root_axis_order);
  ct[0] = c[0].transpose();
  std::vector<std::size_t> offset(n, 0);  // of each object's values in a frame
  std::size_t next = skeleton.root_dofs.size();
  for (std::size_t b = 0; b < skeleton.bones.size(); ++b) {
    const AcclaimBone& bone = skeleton.bones[b];
    Object& o = objects[b + 1];
    o.name = bone.name;
    o.parent = bone.parent ? *bone.parent + 1 : 0;
    o.file = file_index;
    o.fixed_offset = true;
    o.zone.push_back(bone.length * bone.direction);
    c[b + 1] = axis_frame(bone.axis_angles, bone.axis_order);
    ct[b + 1] = c[b + 1].transpose();
    offset[b + 1] = next;
    next += bone.dofs.size();
  }
  assert(next == motion.values_per_frame);
  for (Object& o : objects) {
    o.world.resize(motion.frames);
  }
  // Root rotations, in its order (translations apart).
  std::vector<int> root_axes;
  std::vector<double> root_angles(skeleton.root_dofs.size());
  for (const AcclaimDof& d : skeleton.root_dofs) {
    if (!d.translation) {
      root_axes.push_back(d.axis);
    }
  }
  for (std::size_t f = 0; f < motion.frames; ++f) {
    const double* v = motion.frame(f);
    RigidTransform& root = objects[0].world[f];
    root.translation = skeleton.root_position;
    std::size_t r = 0;
    for (std::size_t k = 0; k < skeleton.root_dofs.size(); ++k) {
      const AcclaimDof& d = skeleton.root_dofs[k];
      if (d.translation) {
        root.translation[d.axis] += v[k];
      } else {
        root_angles[r++] = v[k];
      }
    }
    root.rotation = c[0] *
                    ordered_rotation(
                        r, [&](std::size_t k) { return root_axes[k]; }, root_angles.data()) *
                    ct[0];
    for (std::size_t b = 0; b < skeleton.bones.size(); ++b) {
      const AcclaimBone& bone = skeleton.bones[b];
      const Object& parent = objects[*objects[b + 1].parent];
      const RigidTransform& p = parent.world[f];
      RigidTransform& w = objects[b + 1].world[f];
      // The bone starts where its parent ends (the root's position for the root's children).
      w.translation = bone.parent ? p.apply(parent.zone[1]) : p.translation;
      const Eigen::Matrix3d m = ordered_rotation(
          bone.dofs.size(), [&](std::size_t k) { return bone.dofs[k].axis; }, v + offset[b + 1]);
      w.rotation = p.rotation * c[b + 1] * m * ct[b + 1];
    }
  }
  mark_props(objects);
  return objects;
}

}  // namespace stillpoint
