#pragma once
// glTF 2.0 (.gltf, .glb) takes, read through Assimp.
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
// may skip frames, which are then interpolated), at the keys' own times.
// World units are metres (glTF's unit). Node scales are factored out of the poses (they must
// be uniform): positions stay in metres and the zones are scaled with their nodes.

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/take.hpp"

namespace stillpoint {

struct GltfTake {
  std::vector<Object> objects;  // animated nodes and skin bones, parents before children
  std::size_t frames = 0;
  double frame_time = 0.0;  // seconds
};

// Objects are the nodes that are animated or are bones of a skin; an object's parent is its
// nearest such ancestor. In a file with skins, every object with no bone above or below it
// is a prop (prop_from_file); otherwise props are marked by mark_props (kernel/take.hpp): a
// root object without child objects, or every part of a small hierarchy beside a skeleton.
// An object's zone spans the bounding boxes of its meshes and of those on nodes below it
// that are not animated (an animated empty carrying its mesh on a child node; skinned
// meshes only on the object's own node). Throws InputError naming the file for anything
// Assimp cannot read, a file without animation, keys on no regular grid or a non-uniform scale.
GltfTake read_gltf(const std::string& path, std::size_t file_index);

}  // namespace stillpoint
