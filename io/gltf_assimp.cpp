#include "io/gltf_assimp.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "io/coordinate_limit.hpp"
#include "io/file_bytes.hpp"
#include "io/frame_grid.hpp"
#include "io/gltf_samplers.hpp"
#include "io/input_error.hpp"
#include "kernel/slerp.hpp"

namespace stillpoint {
namespace {

// The samplers of a channel's translation, rotation and scale (ChannelPath order); nullptr for
// a linear one.
using PathSamplers = std::array<const ChannelSampler*, 3>;

struct Channel {
  const aiNodeAnim* anim = nullptr;
  double ticks_per_second = 1.0;
  unsigned animation = 0;  // its index in the scene
  PathSamplers samplers{};
};

// Whether every key of `keys` holds the value of the first.
template <class Key>
bool constant_keys(const Key* keys, unsigned n) {
  return std::all_of(keys, keys + n, [&](const Key& k) { return k.mValue == keys[0].mValue; });
}

// Whether a channel's keys never change its node's transform: every path's keys the same,
// and no cubic spline leaving them (a tangent that is not zero).
bool still_channel(const aiNodeAnim& a, const PathSamplers& samplers) {
  const auto flat = [](const ChannelSampler* s) {
    const auto zero = [](const Eigen::Vector4d& v) { return v.isZero(0.0); };
    return s == nullptr || (std::all_of(s->in_tangents.begin(), s->in_tangents.end(), zero) &&
                            std::all_of(s->out_tangents.begin(), s->out_tangents.end(), zero));
  };
  return constant_keys(a.mPositionKeys, a.mNumPositionKeys) &&
         constant_keys(a.mRotationKeys, a.mNumRotationKeys) &&
         constant_keys(a.mScalingKeys, a.mNumScalingKeys) &&
         std::all_of(samplers.begin(), samplers.end(), flat);
}

double seconds(double ticks, double tps) {
  return ticks / tps;
}

// Whether every key of `keys` holds the value of the first to within a millionth of it (or of
// 1): the scale keys Assimp makes of an FBX node's curves vary so by rounding. A rotation key
// may be the first's quaternion negated, the same rotation.
template <class Key>
bool nearly_constant_keys(const Key* keys, unsigned n) {
  constexpr bool rotation = std::is_same_v<decltype(keys[0].mValue), aiQuaternion>;
  const auto components = [](const auto& v) {
    if constexpr (rotation) {
      return std::array<double, 4>{v.w, v.x, v.y, v.z};
    } else {
      return std::array<double, 4>{v.x, v.y, v.z, 0.0};
    }
  };
  const std::array<double, 4> first = components(keys[0].mValue);
  const auto near = [&](const std::array<double, 4>& c, double sign) {
    for (std::size_t i = 0; i < 4; ++i) {
      if (!(std::abs(sign * c[i] - first[i]) <= 1e-6 * std::max(1.0, std::abs(first[i])))) {
        return false;
      }
    }
    return true;
  };
  return std::all_of(keys, keys + n, [&](const Key& k) {
    const std::array<double, 4> c = components(k.mValue);
    return near(c, 1.0) || (rotation && near(c, -1.0));
  });
}

// Whether `n` keys skip a frame of the take's grid (its first frame at `start` seconds,
// `frame_time` apart) between their first and last: they lie on fewer frames than that span
// holds. Keys lie on the grid (frame_grid).
template <class Key>
bool skips_frames(const Key* keys, unsigned n, double tps, double start, double frame_time) {
  std::set<long long> frames;
  for (unsigned k = 0; k < n; ++k) {
    frames.insert(std::llround((seconds(keys[k].mTime, tps) - start) / frame_time));
  }
  return !frames.empty() &&
         static_cast<long long>(frames.size()) < *frames.rbegin() - *frames.begin() + 1;
}

// Index of the last key at or before t (keys sorted by time), clamped to 0: a binary
// search, as every frame samples every channel.
template <class Key>
std::size_t key_before(const Key* keys, unsigned n, double t, double tps) {
  const Key* after = std::upper_bound(keys, keys + n, t, [tps](double time, const Key& key) {
    return time < seconds(key.mTime, tps);
  });
  return after == keys ? 0 : static_cast<std::size_t>(after - keys) - 1;
}

// Appends the times of `keys` (seconds) to `out`, unless there is a single key: that is a
// constant (Assimp also writes one for each path a channel does not animate) and says nothing
// of the frames.
template <class Key>
void append_key_times(const Key* keys, unsigned n, double tps, std::vector<double>& out) {
  for (unsigned k = 0; n > 1 && k < n; ++k) {
    out.push_back(seconds(keys[k].mTime, tps));
  }
}

template <class Key>
double key_blend(const Key* keys, unsigned n, std::size_t k, double t, double tps) {
  if (k + 1 >= n) {
    return 0.0;
  }
  const double t0 = seconds(keys[k].mTime, tps), t1 = seconds(keys[k + 1].mTime, tps);
  return t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
}

// Keys from which poses can be computed, of one node of `path`: in time order, finite
// translations of magnitude at most kMaxCoordinate (file units, as BVH's), finite rotations
// of nonzero length (normalised when sampled) and finite scales (whether the node stays rigid
// is decided on its poses). Throws InputError naming the node and the key otherwise: a NaN in
// a binary buffer is no JSON error and reaches the keys as Assimp read it.
// `name`: the node's name as the file gives it.
void check_keys(const aiNodeAnim& a, const std::string& name, const std::string& path) {
  const std::string node = quote_bytes(name);
  const auto fail = [&](const char* what, unsigned k, unsigned n, const std::string& expected) {
    throw InputError(path, 0,
                     "node " + node + ": " + what + " key " + std::to_string(k + 1) + " of " +
                         std::to_string(n) + " " + expected);
  };
  // Sampling searches the keys by time (key_before); non-finite times are refused with the
  // others' (read_gltf_assimp).
  const auto in_order = [&](const auto* keys, unsigned n, const char* what) {
    for (unsigned k = 1; k < n; ++k) {
      if (keys[k].mTime < keys[k - 1].mTime) {
        fail(what, k, n, "comes before the key before it, expected keys in time order");
      }
    }
  };
  in_order(a.mPositionKeys, a.mNumPositionKeys, "translation");
  in_order(a.mRotationKeys, a.mNumRotationKeys, "rotation");
  in_order(a.mScalingKeys, a.mNumScalingKeys, "scale");
  for (unsigned k = 0; k < a.mNumPositionKeys; ++k) {
    const aiVector3D& v = a.mPositionKeys[k].mValue;
    for (const double x : {double{v.x}, double{v.y}, double{v.z}}) {
      if (!std::isfinite(x)) {
        fail("translation", k, a.mNumPositionKeys, "is not a finite number, expected finite keys");
      }
      if (std::abs(x) > kMaxCoordinate) {
        fail("translation", k, a.mNumPositionKeys,
             std::string("is beyond ") + kMaxCoordinateText + ", expected coordinates within it");
      }
    }
  }
  for (unsigned k = 0; k < a.mNumRotationKeys; ++k) {
    const aiQuaternion& q = a.mRotationKeys[k].mValue;
    const double c[4] = {q.w, q.x, q.y, q.z};
    if (!std::all_of(c, c + 4, [](double x) { return std::isfinite(x); })) {
      fail("rotation", k, a.mNumRotationKeys, "is not finite, expected a unit quaternion");
    }
    if (std::all_of(c, c + 4, [](double x) { return x == 0.0; })) {
      fail("rotation", k, a.mNumRotationKeys, "is zero, expected a unit quaternion");
    }
  }
  for (unsigned k = 0; k < a.mNumScalingKeys; ++k) {
    const aiVector3D& v = a.mScalingKeys[k].mValue;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      fail("scale", k, a.mNumScalingKeys, "is not a finite number, expected finite keys");
    }
  }
}

Eigen::Vector3d vec(const aiVector3D& v) {
  return {v.x, v.y, v.z};
}

// The cubic Hermite spline from v0 (out-tangent b0) to v1 (in-tangent a1) over dt seconds, at
// s in [0, 1] of the way (glTF 2.0, Appendix C, "Cubic Spline Interpolation").
Eigen::Vector4d hermite(const Eigen::Vector4d& v0, const Eigen::Vector4d& b0,
                        const Eigen::Vector4d& v1, const Eigen::Vector4d& a1, double s, double dt) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + dt * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
         dt * (s3 - s2) * a1;
}

// A channel's value at time t (seconds) between its keys, as its sampler says: linearly
// (nullptr), held (STEP) or along the cubic spline through the keys. `value(k)`: key k's
// value as a 4-vector.
template <class Key, class Value>
Eigen::Vector4d sample(const Key* keys, unsigned n, double t, double tps,
                       const ChannelSampler* sampler, const Value& value) {
  const std::size_t k = key_before(keys, n, t, tps);
  const double a = key_blend(keys, n, k, t, tps);
  if (a == 0.0 || (sampler != nullptr && sampler->interpolation == KeyInterpolation::step)) {
    return value(k);
  }
  if (sampler != nullptr && sampler->interpolation == KeyInterpolation::cubic_spline) {
    const double dt = seconds(keys[k + 1].mTime - keys[k].mTime, tps);
    return hermite(value(k), sampler->out_tangents[k], value(k + 1), sampler->in_tangents[k + 1], a,
                   dt);
  }
  return (1 - a) * value(k) + a * value(k + 1);
}

Eigen::Vector3d sample_vector(const aiVectorKey* keys, unsigned n, double t, double tps,
                              const ChannelSampler* sampler) {
  return sample(keys, n, t, tps, sampler,
                [&](std::size_t k) {
                  const aiVector3D& v = keys[k].mValue;
                  return Eigen::Vector4d(v.x, v.y, v.z, 0.0);
                })
      .head<3>();
}

Eigen::Quaterniond quat(const aiQuaternion& q) {
  return {q.w, q.x, q.y, q.z};
}

// Linear rotation keys are slerped (glTF 2.0, "Animation samplers"); a cubic spline's
// components are interpolated and the result normalised.
Eigen::Quaterniond sample_rotation(const aiQuatKey* keys, unsigned n, double t, double tps,
                                   const ChannelSampler* sampler) {
  if (sampler == nullptr) {
    const std::size_t k = key_before(keys, n, t, tps);
    const double a = key_blend(keys, n, k, t, tps);
    const Eigen::Quaterniond q0 = quat(keys[k].mValue).normalized();
    return a == 0.0 ? q0 : slerp(q0, quat(keys[k + 1].mValue).normalized(), a);
  }
  const Eigen::Vector4d q = sample(keys, n, t, tps, sampler, [&](std::size_t k) {
    const aiQuaternion& v = keys[k].mValue;
    return Eigen::Vector4d(v.x, v.y, v.z, v.w);  // glTF's order
  });
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
}

Eigen::Matrix4d matrix(const aiMatrix4x4& m) {
  Eigen::Matrix4d r;
  r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return r;
}

Eigen::Matrix4d trs(const Eigen::Vector3d& t, const Eigen::Quaterniond& r,
                    const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

// Assimp splits an FBX node's transform into a chain of helper nodes above the node itself,
// "<node>_$AssimpFbx$_Translation", "..._PreRotation" and so on (pivots, pre- and
// post-rotations). Its keys go either on the node itself, the whole local transform with the
// static parts folded in (Assimp's simple animation), or on the helpers, part by part. The
// node at the chain's end carries the node's name and, through forward kinematics, the whole
// transform: it stands for the chain, and the helpers are never objects. (Assimp's option to
// fold the chain into one node, AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS false, drops
// pre-rotations from the keys: measured on a pre-rotated node, 90 degrees off.)
constexpr std::string_view kFbxChain = "_$AssimpFbx$_";

bool is_fbx_chain_helper(const std::string& name) {
  return name.find(kFbxChain) != std::string::npos;
}

std::string fbx_chain_node(const std::string& name) {
  return name.substr(0, name.find(kFbxChain));
}

// A number from the scene's metadata, which Assimp stores as float, double or integer.
std::optional<double> metadata_number(const aiScene& scene, const char* key) {
  const aiMetadata* meta = scene.mMetaData;
  if (meta == nullptr) {
    return std::nullopt;
  }
  float f = 0.0f;
  double d = 0.0;
  int i = 0;
  if (meta->Get(key, d)) {
    return d;
  }
  if (meta->Get(key, f)) {
    return static_cast<double>(f);
  }
  if (meta->Get(key, i)) {
    return static_cast<double>(i);
  }
  return std::nullopt;
}

// An FBX file's unit and up axis from its GlobalSettings, as Assimp hands them on:
// UnitScaleFactor is centimetres per unit (1 when absent, FBX's default); UpAxis 0, 1, 2 is
// X, Y, Z, and UpAxisSign its sign.
void fbx_units_and_up(const aiScene& scene, const std::string& path, GltfTake& out) {
  const std::optional<double> factor = metadata_number(scene, "UnitScaleFactor");
  if (factor && !(*factor > 0.0 && std::isfinite(*factor))) {
    throw InputError(path, 0,
                     "UnitScaleFactor is not a positive number, expected centimetres "
                     "per unit (1 for centimetres, 100 for metres)");
  }
  out.metres_per_unit = 0.01 * factor.value_or(1.0);
  char reason[96];
  std::snprintf(reason, sizeof reason,
                factor ? "FBX UnitScaleFactor %g (centimetres per unit)"
                       : "FBX without UnitScaleFactor: centimetres",
                factor.value_or(1.0));
  out.unit_reason = reason;
  const std::optional<double> axis = metadata_number(scene, "UpAxis");
  const std::optional<double> sign = metadata_number(scene, "UpAxisSign");
  if (axis && (*axis == 0.0 || *axis == 1.0 || *axis == 2.0)) {
    out.up = Eigen::Vector3d::Unit(static_cast<int>(*axis)) * (sign && *sign < 0.0 ? -1.0 : 1.0);
  }
}

// The index of the clip called `clip`, or numbered `clip` (1-based) when none is called so.
// Throws InputError naming the file's clips when it has no such clip.
unsigned clip_index(const std::vector<Clip>& clips, const std::string& clip,
                    const std::string& path) {
  for (unsigned a = 0; a < clips.size(); ++a) {
    if (clips[a].name == clip) {
      return a;
    }
  }
  unsigned number = 0;
  const auto [end, ec] = std::from_chars(clip.data(), clip.data() + clip.size(), number);
  if (ec == std::errc() && end == clip.data() + clip.size() && number >= 1 &&
      number <= clips.size()) {
    return number - 1;
  }
  constexpr std::size_t kNamesShown = 12;
  constexpr std::size_t kNameBytes = 80;  // whole, for --clip, unless a name is that long
  std::string names;
  for (std::size_t a = 0; a < clips.size() && a < kNamesShown; ++a) {
    names += (a ? ", " : "") + quote_bytes(clips[a].name, kNameBytes);
  }
  if (clips.size() > kNamesShown) {
    names += ", ...";
  }
  throw InputError(path, 0,
                   "no animation " + quote_bytes(clip, kNameBytes) +
                       ", expected the name or the number (1 to " + std::to_string(clips.size()) +
                       ") of one of its animations: " + names);
}

// The index `v` gives into the file's `nodes`; nullopt when it is none of them.
std::optional<std::size_t> node_index(const nlohmann::json& nodes, const nlohmann::json& v) {
  if (!v.is_number_unsigned() || v.get<std::size_t>() >= nodes.size()) {
    return std::nullopt;
  }
  return v.get<std::size_t>();
}

// The aiNode of each of a glTF file's nodes (its JSON `j`), by index: Assimp's nodes
// `ai_nodes` (depth-first, children in order) are the file's scene's roots and the nodes
// below them in that order, under a root of Assimp's own when there are several, each with the
// file's name when it has one. nullptr for a node outside the scene; empty when the file's
// nodes do not match Assimp's.
std::vector<aiNode*> assimp_nodes_of(const nlohmann::json& j,
                                     const std::vector<aiNode*>& ai_nodes) {
  if (!j.is_object() || !j.contains("nodes") || !j["nodes"].is_array() || !j.contains("scenes") ||
      !j["scenes"].is_array() || ai_nodes.size() > 100000) {
    return {};
  }
  const nlohmann::json& nodes = j["nodes"];
  const auto index = [&](const nlohmann::json& v) { return node_index(nodes, v); };
  const std::size_t scene_index =
      j.contains("scene") && j["scene"].is_number_unsigned() ? j["scene"].get<std::size_t>() : 0;
  if (scene_index >= j["scenes"].size() || !j["scenes"][scene_index].contains("nodes") ||
      !j["scenes"][scene_index]["nodes"].is_array()) {
    return {};
  }
  // The file's nodes in Assimp's order: its scene's roots, under a root of Assimp's own when
  // there are several.
  std::vector<std::size_t> order;
  std::vector<char> seen(nodes.size(), 0);
  std::vector<std::size_t> todo;
  const nlohmann::json& roots = j["scenes"][scene_index]["nodes"];
  for (auto r = roots.rbegin(); r != roots.rend(); ++r) {
    const auto i = index(*r);
    if (!i) {
      return {};
    }
    todo.push_back(*i);
  }
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    if (seen[i]) {
      return {};  // a node reached twice: no tree
    }
    seen[i] = 1;
    order.push_back(i);
    const nlohmann::json& node = nodes[i];
    if (node.is_object() && node.contains("children") && node["children"].is_array()) {
      const nlohmann::json& children = node["children"];
      for (auto c = children.rbegin(); c != children.rend(); ++c) {
        const auto k = index(*c);
        if (!k) {
          return {};
        }
        todo.push_back(*k);
      }
    }
  }
  const std::size_t wrapper = roots.size() == 1 ? 0 : 1;
  if (ai_nodes.size() != order.size() + wrapper) {
    return {};
  }
  std::vector<aiNode*> ai_of(nodes.size(), nullptr);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const nlohmann::json& node = nodes[order[k]];
    aiNode* ai = ai_nodes[k + wrapper];
    const std::string name = node.is_object() && node.contains("name") && node["name"].is_string()
                                 ? node["name"].get<std::string>()
                                 : std::string();
    if (!name.empty() && name != ai->mName.C_Str()) {
      return {};
    }
    ai_of[order[k]] = ai;
  }
  return ai_of;
}

// How many nodes have each name.
std::map<std::string, std::size_t> name_counts(const std::vector<aiNode*>& nodes) {
  std::map<std::string, std::size_t> named;
  for (const aiNode* n : nodes) {
    ++named[n->mName.C_Str()];
  }
  return named;
}

// Node names that several nodes share, keyed by an animation (two rigs with the same bone
// names): Assimp hands a glTF animation's keys on by node name, though the file's channels
// target nodes by index (glTF 2.0, "animations"). From the file's own JSON, a channel of a
// shared name whose animation targets a single node of that name is that node's: the node
// gets a name of its own ("WRIST" + '\x1f' + its index in the file) and so does the channel.
// Returns the names given, each with the node's own; empty when nothing was renamed: an FBX
// file, no shared name keyed, or a file whose nodes, scenes or animations do not match
// Assimp's (the shared names are then refused where channels are read). `ai_nodes`: the
// scene's nodes depth-first, children in order; `j` the file's JSON and `ai_of` its nodes'
// aiNodes (assimp_nodes_of), empty for an FBX file.
std::map<std::string, std::string> give_keyed_nodes_names_of_their_own(
    aiScene& scene, const std::vector<aiNode*>& ai_nodes, const nlohmann::json& j,
    const std::vector<aiNode*>& ai_of) {
  if (ai_of.empty()) {
    return {};
  }
  const std::map<std::string, std::size_t> named = name_counts(ai_nodes);
  const auto shared = [&](const std::string& name) {
    const auto it = named.find(name);
    return it != named.end() && it->second > 1;
  };
  bool keyed_shared = false;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    for (unsigned c = 0; c < scene.mAnimations[a]->mNumChannels; ++c) {
      keyed_shared = keyed_shared || shared(scene.mAnimations[a]->mChannels[c]->mNodeName.C_Str());
    }
  }
  if (!keyed_shared) {
    return {};
  }
  if (!j.contains("animations") || !j["animations"].is_array() ||
      j["animations"].size() != scene.mNumAnimations) {
    return {};
  }
  const nlohmann::json& nodes = j["nodes"];
  const auto index = [&](const nlohmann::json& v) { return node_index(nodes, v); };
  std::map<std::string, std::string> given;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    std::vector<std::size_t> targets;
    const nlohmann::json& anim = j["animations"][a];
    if (anim.is_object() && anim.contains("channels") && anim["channels"].is_array()) {
      for (const nlohmann::json& ch : anim["channels"]) {
        if (ch.is_object() && ch.contains("target") && ch["target"].is_object() &&
            ch["target"].contains("node")) {
          if (const auto i = index(ch["target"]["node"]); i && ai_of[*i]) {
            targets.push_back(*i);
          }
        }
      }
    }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (unsigned c = 0; c < scene.mAnimations[a]->mNumChannels; ++c) {
      aiNodeAnim* channel = scene.mAnimations[a]->mChannels[c];
      const std::string name = channel->mNodeName.C_Str();
      if (!shared(name)) {
        continue;
      }
      std::vector<std::size_t> mine;
      for (const std::size_t i : targets) {
        const std::string current = ai_of[i]->mName.C_Str();
        const auto it = given.find(current);
        if ((it == given.end() ? current : it->second) == name) {
          mine.push_back(i);
        }
      }
      if (mine.size() != 1) {
        continue;  // refused where channels are read
      }
      const std::string unique = name + '\x1f' + std::to_string(mine[0]);
      given[unique] = name;
      ai_of[mine[0]]->mName.Set(unique);
      channel->mNodeName.Set(unique);
    }
  }
  return given;
}

// The sampler of each path of each channel that is not linear (`shapes`, by the file's
// animation and node indices), by Assimp's channel: the channel of the node's aiNode (`ai_of`)
// or, when the file's nodes do not match Assimp's, of the node's name when no other node has
// it. Throws InputError when the channel cannot be told, or its keys are not the sampler's.
std::map<const aiNodeAnim*, PathSamplers> channel_samplers(
    const aiScene& scene, const std::map<ChannelTarget, ChannelSampler>& shapes,
    const nlohmann::json& j, const std::vector<aiNode*>& ai_of, const std::string& path) {
  std::map<const aiNodeAnim*, PathSamplers> out;
  if (shapes.empty()) {
    return out;
  }
  const nlohmann::json* nodes =
      j.is_object() && j.contains("nodes") && j["nodes"].is_array() ? &j["nodes"] : nullptr;
  // The file's name of node i; empty when it has none.
  const auto file_name = [&](std::size_t i) {
    return nodes != nullptr && i < nodes->size() && (*nodes)[i].is_object() &&
                   (*nodes)[i].contains("name") && (*nodes)[i]["name"].is_string()
               ? (*nodes)[i]["name"].get<std::string>()
               : std::string();
  };
  std::map<std::string, std::size_t> file_names;
  for (std::size_t i = 0; nodes != nullptr && i < nodes->size(); ++i) {
    ++file_names[file_name(i)];
  }
  for (const auto& [target, shape] : shapes) {
    const auto [a, i, channel_path] = target;
    const std::string what = "animation " + std::to_string(a + 1) + "'s channel of node " +
                             std::to_string(i) + ", not linear,";
    std::string name;
    if (i < ai_of.size() && ai_of[i] != nullptr) {
      name = ai_of[i]->mName.C_Str();
    } else if (!file_name(i).empty() && file_names[file_name(i)] == 1) {
      name = file_name(i);
    }
    const aiNodeAnim* channel = nullptr;
    std::size_t found = 0;
    for (unsigned c = 0;
         !name.empty() && a < scene.mNumAnimations && c < scene.mAnimations[a]->mNumChannels; ++c) {
      if (name == scene.mAnimations[a]->mChannels[c]->mNodeName.C_Str()) {
        channel = scene.mAnimations[a]->mChannels[c];
        ++found;
      }
    }
    if (found != 1) {
      throw InputError(path, 0,
                       what +
                           " is not one of the channels Assimp read, expected its keys "
                           "tied to the node");
    }
    const unsigned keys = channel_path == ChannelPath::translation ? channel->mNumPositionKeys
                          : channel_path == ChannelPath::rotation  ? channel->mNumRotationKeys
                                                                   : channel->mNumScalingKeys;
    if (shape.interpolation == KeyInterpolation::cubic_spline && shape.in_tangents.size() != keys) {
      throw InputError(path, 0,
                       what + " has " + std::to_string(shape.in_tangents.size()) +
                           " tangents for " + std::to_string(keys) +
                           " keys, expected a pair per key");
    }
    out[channel][static_cast<std::size_t>(channel_path)] = &shape;
  }
  return out;
}

}  // namespace

GltfTake read_gltf_assimp(const std::string& path, const std::string& clip) {
  const std::string format = assimp_format_of(path);
  const bool fbx = format == "FBX";
  Assimp::Importer importer;
  if (importer.ReadFile(path, aiProcess_ValidateDataStructure) == nullptr ||
      importer.GetScene()->mRootNode == nullptr) {
    throw InputError(path, 0, "cannot read as " + format + ": " + importer.GetErrorString());
  }
  // Owned here: names are changed (give_keyed_nodes_names_of_their_own).
  const std::unique_ptr<aiScene> owned(importer.GetOrphanedScene());
  const aiScene* scene = owned.get();
  if (scene->mNumAnimations == 0) {
    throw InputError(path, 0, "no animation, expected an animated " + format + " take");
  }
  std::vector<aiNode*> nodes;    // depth-first, children in order
  std::vector<int> node_parent;  // index into nodes, -1 for the root
  // At most one node beyond the limit (refused once the keys are checked).
  std::vector<std::pair<aiNode*, int>> stack{{owned->mRootNode, -1}};
  while (!stack.empty() && nodes.size() <= 100000) {
    const auto [n, p] = stack.back();
    stack.pop_back();
    nodes.push_back(n);
    node_parent.push_back(p);
    for (unsigned c = n->mNumChildren; c-- > 0;) {
      stack.emplace_back(n->mChildren[c], static_cast<int>(nodes.size() - 1));
    }
  }
  // A glTF file's own JSON, for what Assimp does not hand on.
  std::string bytes;
  GltfParts parts;  // views of `bytes`
  nlohmann::json file_json;
  std::vector<aiNode*> ai_of;
  if (!fbx) {
    bytes = file_bytes(path, "a glTF file");
    parts = gltf_parts(bytes);
    file_json = nlohmann::json::parse(parts.json, nullptr, false);
    ai_of = assimp_nodes_of(file_json, nodes);
  }
  // A node's name as the file gives it (objects, bones, cameras and lights by it).
  const std::map<std::string, std::string> own_names =
      give_keyed_nodes_names_of_their_own(*owned, nodes, file_json, ai_of);
  // The channels that are not linear, and the samplers of their paths.
  const std::map<ChannelTarget, ChannelSampler> shapes =
      fbx ? std::map<ChannelTarget, ChannelSampler>{}
          : non_linear_channels(file_json, parts.bin, path);
  const std::map<const aiNodeAnim*, PathSamplers> samplers =
      channel_samplers(*scene, shapes, file_json, ai_of, path);
  const auto samplers_of = [&](const aiNodeAnim* channel) {
    const auto it = samplers.find(channel);
    return it == samplers.end() ? PathSamplers{} : it->second;
  };
  const auto own_name = [&](const std::string& name) -> const std::string& {
    const auto it = own_names.find(name);
    return it == own_names.end() ? name : it->second;
  };
  // Channels by node name. Animations that key nodes of their own are parts of one take
  // (HUMOTO keeps its object's keys in an animation beside the body's); an animation that
  // keys a node another one read keys is another take (a file of clips: idle, walk, run) and
  // is not read. Animations are read by how many nodes they move, most first, then in file
  // order: the take is the clip that moves most of the rig (Blender's FBX export of every
  // action also writes the ball's action applied to the armature object, its bones frozen).
  // Per animation, the chain nodes it keys and those it moves (a key that changes them).
  std::vector<std::set<std::string>> keys(scene->mNumAnimations), moves(scene->mNumAnimations);
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation* anim = scene->mAnimations[a];
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const std::string node = fbx_chain_node(anim->mChannels[c]->mNodeName.C_Str());
      keys[a].insert(node);
      if (!still_channel(*anim->mChannels[c], samplers_of(anim->mChannels[c]))) {
        moves[a].insert(node);
      }
    }
  }
  std::vector<Clip> clips(scene->mNumAnimations);
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    clips[a].name = scene->mAnimations[a]->mName.C_Str();
    if (clips[a].name.empty()) {
      clips[a].name = "animation " + std::to_string(a + 1);
    }
  }
  std::vector<unsigned> order(scene->mNumAnimations);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](unsigned a, unsigned b) { return moves[a].size() > moves[b].size(); });
  if (!clip.empty()) {
    // The chosen clip first: it is read, and those keying its nodes are not.
    const unsigned chosen = clip_index(clips, clip, path);
    order.erase(std::find(order.begin(), order.end(), chosen));
    order.insert(order.begin(), chosen);
  }
  std::map<std::string, Channel> channels;
  std::vector<double> key_times;  // seconds, of every key of every channel
  std::set<std::string> keyed;    // chain nodes the animations read so far key
  std::set<std::string> moving;   // and those they move
  for (const unsigned a : order) {
    if (std::any_of(keys[a].begin(), keys[a].end(),
                    [&](const std::string& node) { return keyed.count(node) != 0; })) {
      continue;  // another take
    }
    const aiAnimation* anim = scene->mAnimations[a];
    const double tps = anim->mTicksPerSecond > 0 ? anim->mTicksPerSecond : 1.0;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const aiNodeAnim* ch = anim->mChannels[c];
      check_keys(*ch, own_name(ch->mNodeName.C_Str()), path);
      channels[ch->mNodeName.C_Str()] = {ch, tps, a, samplers_of(ch)};
      append_key_times(ch->mPositionKeys, ch->mNumPositionKeys, tps, key_times);
      append_key_times(ch->mRotationKeys, ch->mNumRotationKeys, tps, key_times);
      append_key_times(ch->mScalingKeys, ch->mNumScalingKeys, tps, key_times);
    }
    keyed.insert(keys[a].begin(), keys[a].end());
    moving.insert(moves[a].begin(), moves[a].end());
    clips[a].read = true;
  }
  if (!std::all_of(key_times.begin(), key_times.end(), [](double t) { return std::isfinite(t); })) {
    throw InputError(path, 0, "a key time is not a finite number");
  }
  const auto [earliest, latest] = std::minmax_element(key_times.begin(), key_times.end());
  if (key_times.empty() || !(*latest > *earliest)) {
    throw InputError(path, 0, "fewer than two key times, expected an animation");
  }
  const std::vector<double> times = frame_grid(key_times);
  if (times.empty()) {
    throw InputError(path, 0,
                     "key times lie on no regular grid of frames, expected keys at a frame rate"
                     " (some frames may be skipped)");
  }
  GltfTake out;
  out.clips = std::move(clips);
  out.frames = times.size();
  out.frame_time = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  if (fbx) {
    fbx_units_and_up(*scene, path, out);
    // The paths that move, and those read linearly across frames without a key of their own.
    for (const auto& [name, ch] : channels) {
      const auto count = [&, &ch = ch](const auto* keys, unsigned n) {
        if (n >= 2 && !nearly_constant_keys(keys, n)) {
          ++out.moving_channels;
          out.sparse_channels +=
              skips_frames(keys, n, ch.ticks_per_second, times.front(), out.frame_time) ? 1 : 0;
        }
      };
      count(ch.anim->mPositionKeys, ch.anim->mNumPositionKeys);
      count(ch.anim->mRotationKeys, ch.anim->mNumRotationKeys);
      count(ch.anim->mScalingKeys, ch.anim->mNumScalingKeys);
    }
  } else {
    out.unit_reason = "glTF positions are in metres";
  }
  // Which nodes are objects: animated ones (through a helper of their chain too) and skin
  // bones.
  std::set<std::string> animated;
  std::set<std::string> animated_in_parts;  // chains whose helpers carry keys
  for (const auto& [name, channel] : channels) {
    animated.insert(fbx_chain_node(name));
    if (is_fbx_chain_helper(name)) {
      animated_in_parts.insert(fbx_chain_node(name));
    }
  }
  std::set<std::string> bones;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b) {
      bones.insert(scene->mMeshes[m]->mBones[b]->mName.C_Str());
    }
  }
  if (nodes.size() > 100000) {
    throw InputError(path, 0, "more than 100000 nodes");
  }
  // Assimp ties an animation's keys to the node of their name: when several nodes still have
  // it (an FBX file's rigs with the same bone names; give_keyed_nodes_names_of_their_own
  // tells a glTF file's apart), which one moves cannot be told, and reading the keys would
  // move them all alike without a word.
  {
    const std::map<std::string, std::size_t> named = name_counts(nodes);
    for (const auto& [name, channel] : channels) {
      const auto it = named.find(name);
      if (it != named.end() && it->second > 1) {
        throw InputError(path, 0,
                         std::to_string(it->second) + " nodes are named " + quote_bytes(name) +
                             " and animation " +
                             quote_bytes(scene->mAnimations[channel.animation]->mName.C_Str()) +
                             " keys that name: which of them moves cannot be told (Assimp "
                             "ties keys to nodes by name), expected animated nodes with names of "
                             "their own (rename them, or write each rig to a file of its own)");
      }
    }
  }
  // A chain whose keys all sit on its end node holds the whole local transform there (Assimp
  // folds pre-rotations and the rest into those keys): its helpers' own transforms would count
  // twice, and are taken as the identity.
  std::vector<char> folded(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string name = nodes[i]->mName.C_Str();
    const std::string base = fbx_chain_node(name);
    folded[i] = is_fbx_chain_helper(name) && channels.count(base) != 0 &&
                animated_in_parts.count(base) == 0;
  }
  // A container is no object: a node keyed without ever moving, with no mesh of its own or
  // below it that would count for it (unskinned, on nodes that are no objects), that is no
  // skin bone, has no object above it and holds nodes that are objects (Blender's armature
  // object in its FBX export, keyed constant on every frame; its glTF export does not key
  // it). A joint inside a skeleton keyed constant (the CMU skeleton's LHipJoint) stays one.
  // Nor is a camera or a light (a scene's render set-up, keyed as often as not), unless it
  // carries a mesh or is a bone.
  std::set<std::string> eyes_and_lamps;
  for (unsigned c = 0; c < scene->mNumCameras; ++c) {
    eyes_and_lamps.insert(scene->mCameras[c]->mName.C_Str());
  }
  for (unsigned l = 0; l < scene->mNumLights; ++l) {
    eyes_and_lamps.insert(scene->mLights[l]->mName.C_Str());
  }
  const auto candidate = [&](std::size_t i) {
    const std::string name = nodes[i]->mName.C_Str();
    const bool bone = bones.count(own_name(name)) != 0;
    if (!bone && nodes[i]->mNumMeshes == 0 && eyes_and_lamps.count(own_name(name)) != 0) {
      return false;
    }
    return !is_fbx_chain_helper(name) && (animated.count(name) != 0 || bone);
  };
  std::vector<char> candidate_below(nodes.size(), 0);
  for (std::size_t i = nodes.size(); i-- > 1;) {  // children come after their parents
    const auto p = static_cast<std::size_t>(node_parent[i]);
    candidate_below[p] = candidate_below[p] || candidate_below[i] || candidate(i);
  }
  std::vector<int> object_of(nodes.size(), -1);
  // The nearest object strictly above node i, -1 for none.
  const auto object_above = [&](std::size_t i) {
    int found = -1;
    for (int p = node_parent[i]; p >= 0 && found < 0;
         p = node_parent[static_cast<std::size_t>(p)]) {
      found = object_of[static_cast<std::size_t>(p)];
    }
    return found;
  };
  // Candidates that a mesh on a node below them counts for (the zones below): an unskinned
  // mesh on a node that is no candidate, under no nearer candidate.
  std::vector<char> owns_mesh_below(nodes.size(), 0);
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    if (nodes[j]->mNumMeshes == 0 || candidate(j)) {
      continue;
    }
    const bool unskinned =
        std::any_of(nodes[j]->mMeshes, nodes[j]->mMeshes + nodes[j]->mNumMeshes,
                    [&](unsigned m) { return scene->mMeshes[m]->mNumBones == 0; });
    int p = node_parent[j];
    while (p >= 0 && !candidate(static_cast<std::size_t>(p))) {
      p = node_parent[static_cast<std::size_t>(p)];
    }
    if (p >= 0 && unskinned) {
      owns_mesh_below[static_cast<std::size_t>(p)] = 1;
    }
  }
  // Once the objects above node i are known.
  const auto container = [&](std::size_t i) {
    const std::string name = nodes[i]->mName.C_Str();
    return candidate_below[i] && moving.count(name) == 0 && bones.count(own_name(name)) == 0 &&
           nodes[i]->mNumMeshes == 0 && !owns_mesh_below[i] && object_above(i) < 0;
  };
  // Poses for every object on every frame of the grid: a small file can declare many bones
  // and keys far apart in time, so the poses are bounded by what its keys describe (64 poses
  // a key, at least 2^21 poses, 192 MiB) before any is allocated.
  const std::size_t max_poses = std::max<std::size_t>(64 * key_times.size(), std::size_t{1} << 21);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string name = nodes[i]->mName.C_Str();
    if (!candidate(i) || container(i)) {
      continue;
    }
    if (out.objects.size() + 1 > max_poses / out.frames) {
      throw InputError(path, 0,
                       "more than " + std::to_string(max_poses / out.frames) + " objects over " +
                           std::to_string(out.frames) +
                           " frames, expected at most 64 poses for each of its " +
                           std::to_string(key_times.size()) + " keys");
    }
    const int parent = object_above(i);
    object_of[i] = static_cast<int>(out.objects.size());
    Object o;
    o.name = name;
    if (parent >= 0) {
      o.parent = static_cast<std::size_t>(parent);
    }
    o.world.resize(out.frames);
    out.objects.push_back(std::move(o));
  }
  if (out.objects.empty()) {
    throw InputError(path, 0, "no animated node or skin bone");
  }
  // Forward kinematics of every node on every frame, in double.
  std::vector<Eigen::Matrix4d> world(nodes.size());
  std::vector<Eigen::Matrix4d> world0(nodes.size());  // on frame 0, for the zones
  std::vector<double> scale_of(out.objects.size(), 1.0);
  // Objects whose node is stretched (a non-uniform scale, or the shear a non-uniformly scaled
  // parent gives a child turned in it), from frame 0: their stretch in object coordinates
  // (with a mirror, when its determinant is negative).
  std::vector<std::optional<Eigen::Matrix3d>> stretch_of(out.objects.size());
  std::vector<char> mirrored(out.objects.size(), 0);  // a negative scale, from frame 0
  for (std::size_t f = 0; f < out.frames; ++f) {
    const double t = times[f];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Eigen::Matrix4d local =
          folded[i] ? Eigen::Matrix4d::Identity() : matrix(nodes[i]->mTransformation);
      const auto ch = channels.find(nodes[i]->mName.C_Str());
      if (ch != channels.end()) {
        const aiNodeAnim* a = ch->second.anim;
        const double tps = ch->second.ticks_per_second;
        aiVector3D ps, pp;
        aiQuaternion pr;
        nodes[i]->mTransformation.Decompose(ps, pr, pp);
        const PathSamplers& by = ch->second.samplers;
        const Eigen::Vector3d pos =
            a->mNumPositionKeys
                ? sample_vector(a->mPositionKeys, a->mNumPositionKeys, t, tps, by[0])
                : vec(pp);
        const Eigen::Quaterniond rot =
            a->mNumRotationKeys
                ? sample_rotation(a->mRotationKeys, a->mNumRotationKeys, t, tps, by[1])
                : quat(pr);
        const Eigen::Vector3d scl =
            a->mNumScalingKeys ? sample_vector(a->mScalingKeys, a->mNumScalingKeys, t, tps, by[2])
                               : vec(ps);
        // Keys are bounded and unit quaternions (check_keys), so are their mixes; a cubic
        // spline can leave them between keys.
        if (by[0] != nullptr && !(pos.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
          throw InputError(path, 0,
                           "node " + quote_bytes(own_name(nodes[i]->mName.C_Str())) +
                               ": its translation's cubic spline goes beyond " +
                               kMaxCoordinateText +
                               " between keys, expected coordinates within it");
        }
        if (by[1] != nullptr && !(rot.norm() > 0.5)) {
          throw InputError(path, 0,
                           "node " + quote_bytes(own_name(nodes[i]->mName.C_Str())) +
                               ": its rotation's cubic spline passes through zero between keys, "
                               "expected a unit quaternion");
        }
        local = trs(pos, rot, scl);
      }
      world[i] = node_parent[i] < 0
                     ? local
                     : Eigen::Matrix4d(world[static_cast<std::size_t>(node_parent[i])] * local);
      if (f == 0) {
        world0[i] = world[i];
      }
      if (object_of[i] < 0) {
        continue;
      }
      // An error about node i: its name quoted only then (this loop runs per object-frame).
      const auto fail = [&](const std::string& what) {
        throw InputError(path, 0, "node " + quote_bytes(own_name(nodes[i]->mName.C_Str())) + what);
      };
      // Checked here, not only on the keys: static transforms (an FBX node's matrix) and
      // their products may be out of range too.
      if (!world[i].allFinite()) {
        fail(" has a transform that is not finite on frame " + std::to_string(f) +
             ", expected finite transforms");
      }
      if (world[i].topRightCorner<3, 1>().cwiseAbs().maxCoeff() > kMaxCoordinate) {
        fail(std::string(" lies beyond ") + kMaxCoordinateText + " of the origin on frame " +
             std::to_string(f) + ", expected coordinates within it");
      }
      const Eigen::Matrix3d a3 = world[i].topLeftCorner<3, 3>();
      const double det = a3.determinant();
      const double s = std::cbrt(det);  // negative for a mirror
      if (!(std::abs(s) > 0.0)) {
        fail(" has a zero scale on frame " + std::to_string(f) + ", expected rigid nodes");
      }
      const std::size_t k = static_cast<std::size_t>(object_of[i]);
      Object& o = out.objects[k];
      if (f == 0) {
        mirrored[k] = s < 0.0;
      } else if (mirrored[k] != (s < 0.0)) {
        fail(std::string(mirrored[k] ? " stops being" : " becomes") +
             " mirrored (a negative scale) on frame " + std::to_string(f) +
             ", expected rigid nodes");
      }
      const bool uniform =
          ((a3 / s).transpose() * (a3 / s) - Eigen::Matrix3d::Identity()).norm() <= 1e-3;
      if (uniform && !stretch_of[k]) {
        o.world[f].rotation = Eigen::Quaterniond(a3 / s).normalized().toRotationMatrix();
      } else {
        // A stretched node is rigid when its stretch stays the same: a3 = R P, its pose R and
        // its zone stretched by P. From the polar decomposition a3 = Q S (unique): R = Q and
        // P = S, or for a mirror (det < 0, Q a reflection) R = -Q, a rotation, and P = -S.
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a3, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::Matrix3d q = svd.matrixU() * svd.matrixV().transpose();
        const Eigen::Matrix3d r = s < 0.0 ? Eigen::Matrix3d(-q) : q;
        const Eigen::Matrix3d p = r.transpose() * a3;
        if (f == 0) {
          stretch_of[k] = p;
        } else if (!stretch_of[k] || (p - *stretch_of[k]).norm() > 1e-3 * stretch_of[k]->norm()) {
          fail(" changes its non-uniform scale on frame " + std::to_string(f) +
               ", expected rigid nodes (a scale that is uniform, or the same on every frame)");
        }
        o.world[f].rotation = r;
      }
      o.world[f].translation = world[i].topRightCorner<3, 1>();
      if (f == 0) {
        scale_of[k] = s;
      }
    }
  }
  // Zones: child objects' rest positions (frame 0) and mesh bounds, in metres.
  for (std::size_t k = 0; k < out.objects.size(); ++k) {
    if (out.objects[k].parent) {
      const std::size_t p = *out.objects[k].parent;
      out.objects[k].zone_point_in_parent = out.objects[p].zone.size();
      out.objects[p].zone.push_back(
          out.objects[p].world[0].inverse().apply(out.objects[k].world[0].translation));
    }
  }
  // A mesh counts for its node's object, or for the nearest object above a node that is not
  // animated itself (an animated empty carrying its mesh on a child node); skinned meshes
  // only on an object's own node (a body's mesh is not a zone of the node above it).
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i]->mNumMeshes == 0) {
      continue;
    }
    const bool own = object_of[i] >= 0;
    const int owner = own ? object_of[i] : object_above(i);
    if (owner < 0) {
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(owner);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (unsigned m = 0; m < nodes[i]->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[nodes[i]->mMeshes[m]];
      if (!own && mesh->mNumBones > 0) {
        continue;
      }
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const Eigen::Vector3d x = vec(mesh->mVertices[v]);
        if (!x.allFinite() || x.cwiseAbs().maxCoeff() > kMaxCoordinate) {
          throw InputError(path, 0,
                           "mesh " + quote_bytes(mesh->mName.C_Str()) + " has vertex " +
                               std::to_string(v + 1) + " not a finite number within " +
                               kMaxCoordinateText + ", expected finite vertices");
        }
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    }
    if (std::isfinite(lo.x())) {
      const RigidTransform to_object = out.objects[k].world[0].inverse();
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                     (c & 4) ? hi.z() : lo.z());
        // In the object's coordinates, without its scale (object poses are rigid).
        out.objects[k].zone.push_back(
            own ? Eigen::Vector3d(stretch_of[k] ? Eigen::Vector3d(*stretch_of[k] * corner)
                                                : Eigen::Vector3d(scale_of[k] * corner))
                : to_object.apply((world0[i] * corner.homogeneous()).head<3>()));
      }
    }
  }
  // A file with skins says which objects are the body: the bones and the nodes that carry
  // or ride on them. Every other object, an animated node with no bone above or below it,
  // is a prop, however many parts it has (a cabinet and its drawers). Without skins the
  // hierarchies' sizes decide (mark_props).
  const std::size_t count = out.objects.size();
  std::vector<char> bone(count, 0), bone_above(count, 0), bone_below(count, 0);
  for (std::size_t k = 0; k < count; ++k) {
    bone[k] = bones.count(own_name(out.objects[k].name)) != 0;
    if (const auto p = out.objects[k].parent) {
      bone_above[k] = bone[*p] || bone_above[*p];
    }
  }
  for (std::size_t k = count; k-- > 0;) {
    if (const auto p = out.objects[k].parent) {
      bone_below[*p] = bone_below[*p] || bone[k] || bone_below[k];
    }
  }
  if (std::find(bone.begin(), bone.end(), 1) != bone.end()) {
    for (std::size_t k = 0; k < count; ++k) {
      if (!bone[k] && !bone_above[k] && !bone_below[k]) {
        out.objects[k].prop = true;
        out.objects[k].prop_from_file = true;
      }
    }
  }
  mark_props(out.objects);
  for (Object& o : out.objects) {
    o.name = own_name(o.name);
  }
  return out;
}

}  // namespace stillpoint
