#include "io/gltf_samplers.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/coordinate_limit.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace stillpoint {

namespace {

using Json = nlohmann::json;

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);  // glTF is little-endian, as x86
  return v;
}

// The member `key` of `o`; nullptr when `o` is no object or has none.
const Json* member(const Json& o, const char* key) {
  if (!o.is_object()) {
    return nullptr;
  }
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

// The bytes base64 `text` stands for; nullopt when it is not base64.
std::optional<std::string> base64_decoded(std::string_view text) {
  const auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') {
      return c - 'A';
    }
    if (c >= 'a' && c <= 'z') {
      return c - 'a' + 26;
    }
    if (c >= '0' && c <= '9') {
      return c - '0' + 52;
    }
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  while (!text.empty() && text.back() == '=') {
    text.remove_suffix(1);
  }
  std::string out;
  out.reserve(text.size() / 4 * 3 + 2);
  std::uint32_t bits = 0;
  int have = 0;
  for (const char c : text) {
    const int d = digit(c);
    if (d < 0) {
      return std::nullopt;
    }
    bits = (bits << 6) | static_cast<std::uint32_t>(d);
    have += 6;
    if (have >= 8) {
      have -= 8;
      out.push_back(static_cast<char>((bits >> have) & 0xFF));
    }
  }
  return out;
}

// A relative URI's path, its %XX escapes decoded (glTF 2.0, "URIs").
std::string percent_decoded(std::string_view uri) {
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') {
      return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
      return c - 'a' + 10;
    }
    return c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
  };
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

// The contents of the file's buffers, each read when first asked for.
class Buffers {
 public:
  Buffers(const Json& j, std::string_view bin, const std::string& path)
      : buffers_(member(j, "buffers")), bin_(bin), path_(path) {}

  std::string_view bytes(std::size_t index) {
    if (buffers_ == nullptr || !buffers_->is_array() || index >= buffers_->size()) {
      fail("buffer " + std::to_string(index) + " does not exist");
    }
    auto it = read_.find(index);
    if (it == read_.end()) {
      it = read_.emplace(index, contents((*buffers_)[index], index)).first;
    }
    return it->second;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_, 0, what + ", expected the animation's keys in the file's buffers");
  }

  std::string contents(const Json& buffer, std::size_t index) const {
    const Json* uri = member(buffer, "uri");
    if (uri == nullptr) {
      // A .glb file's binary chunk is its first buffer, the one without a URI.
      return std::string(bin_);
    }
    if (!uri->is_string()) {
      fail("buffer " + std::to_string(index) + "'s uri is not a string");
    }
    const std::string& u = uri->get_ref<const std::string&>();
    if (u.rfind("data:", 0) == 0) {
      const std::size_t comma = u.find(',');
      const std::optional<std::string> data =
          comma != std::string::npos && comma >= 12 && u.compare(comma - 7, 7, ";base64") == 0
              ? base64_decoded(std::string_view(u).substr(comma + 1))
              : std::nullopt;
      if (!data) {
        fail("buffer " + std::to_string(index) + "'s data URI is not base64");
      }
      return *data;
    }
    const std::filesystem::path beside = std::filesystem::path(path_).parent_path();
    return file_bytes((beside / percent_decoded(u)).string(), "a glTF buffer");
  }

  const Json* buffers_;
  std::string_view bin_;
  const std::string& path_;
  std::map<std::size_t, std::string> read_;
};

// A count, index or offset of the file: `fallback` when absent.
std::size_t unsigned_or(const Json& o, const char* key, std::size_t fallback,
                        const std::string& what, const std::string& path) {
  const Json* v = member(o, key);
  if (v == nullptr) {
    return fallback;
  }
  if (!v->is_number_unsigned()) {
    throw InputError(path, 0, what + "'s " + key + " is not a count, expected one");
  }
  return v->get<std::size_t>();
}

// Element k's components of an accessor, as doubles: float, or normalised integers (glTF
// 2.0, "Animation samplers": a rotation's output may be normalised signed or unsigned bytes or
// shorts).
double component(std::string_view at, int type) {
  switch (type) {
    case 5120: {
      std::int8_t c;
      std::memcpy(&c, at.data(), 1);
      return std::max(c / 127.0, -1.0);
    }
    case 5121: {
      std::uint8_t c;
      std::memcpy(&c, at.data(), 1);
      return c / 255.0;
    }
    case 5122: {
      std::int16_t c;
      std::memcpy(&c, at.data(), 2);
      return std::max(c / 32767.0, -1.0);
    }
    case 5123: {
      std::uint16_t c;
      std::memcpy(&c, at.data(), 2);
      return c / 65535.0;
    }
    default: {
      float c;
      std::memcpy(&c, at.data(), 4);
      return c;
    }
  }
}

// The `components`-vectors of accessor `index`, zero beyond `components`; an accessor with no
// buffer view holds zeros (glTF 2.0, "Accessors").
std::vector<Eigen::Vector4d> accessor_vectors(const Json& j, std::size_t index,
                                              std::size_t components, bool rotation,
                                              Buffers& buffers, const std::string& path) {
  const std::string what = "accessor " + std::to_string(index);
  const Json* accessors = member(j, "accessors");
  if (accessors == nullptr || !accessors->is_array() || index >= accessors->size()) {
    throw InputError(path, 0, what + " does not exist, expected the keys' accessor");
  }
  const Json& a = (*accessors)[index];
  if (member(a, "sparse") != nullptr) {
    throw InputError(path, 0,
                     what + " is sparse, expected a cubic spline's tangents in a dense accessor");
  }
  const Json* type = member(a, "type");
  const std::string expected_type = components == 4 ? "VEC4" : "VEC3";
  if (type == nullptr || !type->is_string() || *type != expected_type) {
    throw InputError(path, 0, what + " is not " + expected_type + ", expected the keys' values");
  }
  const std::size_t count = unsigned_or(a, "count", 0, what, path);
  const int ctype = static_cast<int>(unsigned_or(a, "componentType", 0, what, path));
  const Json* normalized = member(a, "normalized");
  const bool is_normalized = normalized != nullptr && normalized->is_boolean() && *normalized;
  std::size_t size = 0;
  if (ctype == 5126) {
    size = 4;
  } else if (rotation && is_normalized && (ctype == 5120 || ctype == 5121)) {
    size = 1;
  } else if (rotation && is_normalized && (ctype == 5122 || ctype == 5123)) {
    size = 2;
  } else {
    throw InputError(path, 0,
                     what + " has component type " + std::to_string(ctype) +
                         ", expected floats (5126), or normalised integers for a rotation");
  }
  std::vector<Eigen::Vector4d> out(count, Eigen::Vector4d::Zero());
  const Json* view_index = member(a, "bufferView");
  if (view_index == nullptr || count == 0) {
    return out;
  }
  const Json* views = member(j, "bufferViews");
  if (!view_index->is_number_unsigned() || views == nullptr || !views->is_array() ||
      view_index->get<std::size_t>() >= views->size()) {
    throw InputError(path, 0, what + "'s buffer view does not exist, expected one");
  }
  const Json& view = (*views)[view_index->get<std::size_t>()];
  const std::string view_what = "buffer view " + std::to_string(view_index->get<std::size_t>());
  const std::string_view buffer =
      buffers.bytes(unsigned_or(view, "buffer", std::size_t(-1), view_what, path));
  const std::size_t view_offset = unsigned_or(view, "byteOffset", 0, view_what, path);
  const std::size_t view_length = unsigned_or(view, "byteLength", 0, view_what, path);
  const std::size_t element = components * size;
  const std::size_t stride = unsigned_or(view, "byteStride", element, view_what, path);
  const std::size_t offset = unsigned_or(a, "byteOffset", 0, what, path);
  // In bytes, without overflow: the view within its buffer, the elements within the view.
  const bool fits = view_offset <= buffer.size() && view_length <= buffer.size() - view_offset &&
                    stride >= element && offset <= view_length && element <= view_length - offset &&
                    count - 1 <= (view_length - offset - element) / stride;
  if (!fits) {
    throw InputError(path, 0,
                     what + " of " + std::to_string(count) + " elements lies beyond its " +
                         view_what + " or buffer, expected it within them");
  }
  const std::string_view data = buffer.substr(view_offset + offset);
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t c = 0; c < components; ++c) {
      out[k][static_cast<Eigen::Index>(c)] = component(data.substr(k * stride + c * size), ctype);
    }
  }
  return out;
}

}  // namespace

GltfParts gltf_parts(const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") != 0) {
    return {bytes, {}};
  }
  const std::string_view all(bytes);
  if (all.size() < 20 || u32_at(all, 16) != 0x4E4F534Au) {  // "JSON"
    return {};
  }
  const std::size_t json_length = std::min<std::size_t>(u32_at(all, 12), all.size() - 20);
  GltfParts parts{all.substr(20, json_length), {}};
  // The binary chunk follows, 4-byte aligned (glTF 2.0, "GLB File Format Specification").
  const std::size_t bin_at = 20 + (json_length + 3) / 4 * 4;
  if (bin_at + 8 <= all.size() && u32_at(all, bin_at + 4) == 0x004E4942u) {  // "BIN\0"
    parts.bin =
        all.substr(bin_at + 8, std::min<std::size_t>(u32_at(all, bin_at), all.size() - bin_at - 8));
  }
  return parts;
}

std::map<ChannelTarget, ChannelSampler> non_linear_channels(const Json& j, std::string_view bin,
                                                            const std::string& path) {
  std::map<ChannelTarget, ChannelSampler> out;
  const Json* animations = member(j, "animations");
  if (animations == nullptr || !animations->is_array()) {
    return out;
  }
  Buffers buffers(j, bin, path);
  for (std::size_t a = 0; a < animations->size(); ++a) {
    const Json& anim = (*animations)[a];
    const Json* channels = member(anim, "channels");
    const Json* samplers = member(anim, "samplers");
    if (channels == nullptr || !channels->is_array() || samplers == nullptr ||
        !samplers->is_array()) {
      continue;
    }
    for (std::size_t c = 0; c < channels->size(); ++c) {
      const Json& ch = (*channels)[c];
      const std::string what =
          "animation " + std::to_string(a + 1) + " channel " + std::to_string(c + 1);
      const Json* target = member(ch, "target");
      const Json* node = target ? member(*target, "node") : nullptr;
      const Json* p = target ? member(*target, "path") : nullptr;
      if (node == nullptr || !node->is_number_unsigned() || p == nullptr || !p->is_string()) {
        continue;  // no node's transform (an extension's target)
      }
      ChannelPath channel_path;
      if (*p == "translation") {
        channel_path = ChannelPath::translation;
      } else if (*p == "rotation") {
        channel_path = ChannelPath::rotation;
      } else if (*p == "scale") {
        channel_path = ChannelPath::scale;
      } else {
        continue;  // morph weights
      }
      const std::size_t s = unsigned_or(ch, "sampler", samplers->size(), what, path);
      if (s >= samplers->size()) {
        throw InputError(path, 0,
                         what + "'s sampler does not exist, expected one of its animation");
      }
      const Json& sampler = (*samplers)[s];
      const Json* mode = member(sampler, "interpolation");
      ChannelSampler shape;
      if (mode == nullptr || *mode == "LINEAR") {
        continue;
      }
      if (*mode == "STEP") {
        shape.interpolation = KeyInterpolation::step;
      } else if (*mode == "CUBICSPLINE") {
        shape.interpolation = KeyInterpolation::cubic_spline;
        const std::string sampler_what =
            "animation " + std::to_string(a + 1) + " sampler " + std::to_string(s + 1);
        const std::size_t input =
            unsigned_or(sampler, "input", std::size_t(-1), sampler_what, path);
        const std::size_t output =
            unsigned_or(sampler, "output", std::size_t(-1), sampler_what, path);
        const Json* accessors = member(j, "accessors");
        if (accessors == nullptr || !accessors->is_array() || input >= accessors->size()) {
          throw InputError(path, 0, sampler_what + "'s input does not exist, expected key times");
        }
        const std::size_t keys = unsigned_or((*accessors)[input], "count", 0, sampler_what, path);
        const bool rotation = channel_path == ChannelPath::rotation;
        const std::vector<Eigen::Vector4d> values =
            accessor_vectors(j, output, rotation ? 4 : 3, rotation, buffers, path);
        if (values.size() != 3 * keys) {
          throw InputError(path, 0,
                           sampler_what + " is CUBICSPLINE with " + std::to_string(keys) +
                               " keys and " + std::to_string(values.size()) +
                               " output values, expected three per key (in-tangent, value, "
                               "out-tangent)");
        }
        for (std::size_t k = 0; k < keys; ++k) {
          for (const Eigen::Vector4d& tangent : {values[3 * k], values[3 * k + 2]}) {
            // A NaN in a binary buffer is no JSON error (and beyond the bound, no pose).
            if (!(tangent.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
              throw InputError(path, 0,
                               sampler_what + "'s tangents of key " + std::to_string(k + 1) +
                                   " are not finite or beyond " + kMaxCoordinateText +
                                   ", expected finite tangents within it");
            }
          }
          shape.in_tangents.push_back(values[3 * k]);
          shape.out_tangents.push_back(values[3 * k + 2]);
        }
      } else {
        throw InputError(path, 0,
                         what + "'s interpolation is " +
                             (mode->is_string() ? quote_bytes(mode->get_ref<const std::string&>())
                                                : std::string("not a string")) +
                             ", expected LINEAR, STEP or CUBICSPLINE");
      }
      out[{a, node->get<std::size_t>(), channel_path}] = std::move(shape);
    }
  }
  return out;
}

}  // namespace stillpoint
