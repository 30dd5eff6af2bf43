#pragma once
// Forward kinematics of a parsed BVH file into take objects.

#include <cstddef>
#include <vector>

#include "io/bvh_file.hpp"
#include "kernel/rigid_transform.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

// Local transform of `joint` on frame `values` (one frame's channel values): translation by
// OFFSET, each component replaced by its position channel when the joint has one, then the
// rotation channels composed in file order (Zrotation Xrotation Yrotation is Rz Rx Ry),
// angles in degrees.
RigidTransform bvh_local_transform(const BvhJoint& joint, const double* values);

// One object per ROOT or JOINT, in file order, with world poses for every frame, zones of
// interest (joint origin, child OFFSETs, End Sites) and the prop flag (mark_props in
// kernel/take.hpp). Object::file is set to `file_index`; parents index into the returned vector.
// Frames are posed on up to `threads` threads (0: one per CPU) when there are many; the poses
// do not depend on it.
std::vector<Object> bvh_objects(const BvhFile& file, std::size_t file_index,
                                std::size_t threads = 0);

}  // namespace stillpoint
