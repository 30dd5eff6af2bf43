#pragma once
// glTF 2.0 (.gltf, .glb) and FBX (.fbx) takes, read through Assimp.
//
// Assimp runs in a helper process, stillpoint-gltf (gltf_helper.cpp), that hands the take
// back as bytes (gltf_stream.hpp): the stillpoint program is linked statically for its
// startup time, and a static program cannot load Assimp's shared library. A crash of the
// reader on a hostile file also becomes a one-line error instead of taking stillpoint down,
// and so does a reader that runs past its time limit (120 s; STILLPOINT_GLTF_TIMEOUT, in
// seconds, overrides it), which is then killed.
//
// glTF stores keys as 32-bit floats; they are widened to double as read and every later step
// (interpolation, forward kinematics) is in double. Frame times come from the file: the
// frames are the regular grid on which every key lies (the smallest key spacing; a channel
// may skip frames, which are then filled as its sampler says: linearly, a rotation by slerp,
// held for STEP, along the cubic spline of the file's tangents for CUBICSPLINE; glTF 2.0,
// "Animation samplers"), at the keys' own times.
// Units: glTF's are metres; an FBX file's are its UnitScaleFactor centimetres (FBX's own
// convention; 1 when the file gives none), positions kept in them. Node scales are factored
// out of the poses: positions stay in those units and the zones are scaled with their nodes.
// A node stretched by a non-uniform scale (a box mesh scaled to its size; the shear of a
// child turned inside such a node) or mirrored by a negative one is rigid when the stretch
// stays the same on every frame: its pose is the rotation of the polar decomposition and its
// zone is stretched (and mirrored). FBX pre-rotations and pivots count as the format defines
// them; the helper nodes into which Assimp splits them ("_$AssimpFbx$_") are never objects.

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/take.hpp"

namespace stillpoint {

struct GltfTake {
  std::vector<Object> objects;  // animated nodes and skin bones, parents before children
  std::size_t frames = 0;
  double frame_time = 0.0;       // seconds
  double metres_per_unit = 1.0;  // of the positions, as the file declares it
  std::string unit_reason;       // where metres_per_unit comes from, for reports
  // The file's up axis (FBX UpAxis and UpAxisSign), a unit coordinate axis; zero when the file
  // does not say (glTF: +Y by its specification, left to the caller).
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  std::vector<Clip> clips;  // every animation of the file, in file order; `file` left at 0
  // FBX only (SparseKeys, kernel/take.hpp): the moving channels read, and those of them whose
  // keys skip frames between their first and last. Both 0 for glTF, whose samplers say how
  // frames between keys are read.
  std::size_t moving_channels = 0;
  std::size_t sparse_channels = 0;
};

// Animations of different nodes are parts of the take; of animations that key the same
// nodes (clips of other takes) only one is read: the one named `clip` (its name, or its
// 1-based number in the file when no animation has that name) when given, otherwise the one
// moving the most nodes, the first of those. Every animation is listed in `clips`.
// Objects are the nodes that are animated or are bones of a skin, but for cameras and lights
// (without a mesh) and containers (a node keyed without ever moving, with no mesh, no bone,
// no object above it and objects below it: an armature node); an object's parent is its nearest
// object ancestor. In a file with skins, every object with no bone above or below it is a prop
// (prop_from_file); otherwise props are marked by mark_props (kernel/take.hpp): a root object
// without child objects, or every part of a small hierarchy beside a skeleton. An object's zone
// spans the bounding boxes of its meshes and of those on nodes below it that are not animated (an
// animated empty carrying its mesh on a child node; skinned meshes only on the object's own node).
// Throws InputError naming the file for anything Assimp cannot read, a file without animation, keys
// of a name that several nodes have (unless the glTF file's channels tell which node they target),
// keys on no regular grid, a zero scale, a non-uniform scale that changes over the frames, a mirror
// that comes or goes or an FBX UnitScaleFactor that is not a positive number, and for a `clip` the
// file does not have.
GltfTake read_gltf(const std::string& path, std::size_t file_index, const std::string& clip = {});

// "FBX" for a path ending in .fbx (any case), else "glTF": the format named in messages.
std::string assimp_format_of(const std::string& path);

}  // namespace stillpoint
