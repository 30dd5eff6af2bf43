#pragma once
// How a glTF file's animation channels run between their keys (glTF 2.0, "Animation
// samplers"). Assimp 5.2 hands on each key's value alone (of a CUBICSPLINE key, the middle of
// its three values) and none of the sampler's interpolation, so both are read here from the
// file's own JSON and buffers. Linked only into the stillpoint-gltf helper, beside
// gltf_assimp.cpp.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace stillpoint {

enum class KeyInterpolation {
  linear,        // mixed in proportion to time (a rotation: slerp)
  step,          // a key's value until the next key
  cubic_spline,  // a Hermite curve through the keys, with each key's in- and out-tangent
};

enum class ChannelPath { translation, rotation, scale };

struct ChannelSampler {
  KeyInterpolation interpolation = KeyInterpolation::linear;
  // cubic_spline: per key, its in-tangent and out-tangent as the file gives them (x, y, z, and
  // w for a rotation, 0 beyond), in the channel's unit per second; empty otherwise.
  std::vector<Eigen::Vector4d> in_tangents;
  std::vector<Eigen::Vector4d> out_tangents;
};

// A glTF file's JSON and, for a .glb file, its binary chunk (empty for a .gltf file), as views
// of `bytes`; both empty for bytes that are a .glb file's without a JSON chunk.
struct GltfParts {
  std::string_view json;
  std::string_view bin;
};
GltfParts gltf_parts(const std::string& bytes);

// A channel's target: the index of its animation and of its node in the file's own arrays,
// and its path.
using ChannelTarget = std::tuple<std::size_t, std::size_t, ChannelPath>;

// The channels of a glTF file (`json`: its JSON, parsed, a discarded value when it is none;
// `bin`: a .glb file's binary chunk, gltf_parts; read from `path`) whose sampler is STEP or
// CUBICSPLINE, by target; channels of other paths (morph
// weights) are left out. A cubic spline's tangents are read from its output accessor (as
// float, or as normalised integers for a rotation), in a .glb file's binary chunk, a data URI
// or a file beside `path`. Throws InputError naming `path` for a sampler or accessor that
// cannot be read: an unknown interpolation, a cubic spline's output other than three values
// per key, a sparse accessor, or an accessor beyond its buffer. An unparsable JSON gives no
// channel here (Assimp's reading says what is wrong with it).
std::map<ChannelTarget, ChannelSampler> non_linear_channels(const nlohmann::json& json,
                                                            std::string_view bin,
                                                            const std::string& path);

}  // namespace stillpoint
