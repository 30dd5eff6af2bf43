#include "io/gltf_stream.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace stillpoint {
namespace {

constexpr std::string_view kMagic = "stillpoint-gltf/5\n";
constexpr std::uint64_t kNoParent = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kNoZonePoint = std::numeric_limits<std::uint64_t>::max();
constexpr std::size_t kPoseBytes = 12 * sizeof(double);

template <class T>
void put(std::ostream& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.write(bytes, sizeof(T));
}

void put_string(std::ostream& out, const std::string& s) {
  put<std::uint64_t>(out, s.size());
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }

  // A count of items of at least `item_bytes` each that must fit in what is left.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (item_bytes > 0 && n > (bytes_.size() - at_) / item_bytes) {
      fail();
    }
    return static_cast<std::size_t>(n);
  }

  std::string string() {
    const std::size_t n = count(1);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }

  bool magic() {
    if (bytes_.substr(0, kMagic.size()) != kMagic) {
      return false;
    }
    at_ = kMagic.size();
    return true;
  }

  bool done() const { return at_ == bytes_.size(); }

  [[noreturn]] void fail() const {
    throw InputError(path_, 0,
                     "cannot read glTF: the stillpoint-gltf helper's output is malformed");
  }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) {
      fail();
    }
  }

  std::string_view bytes_;
  const std::string& path_;
  std::size_t at_ = 0;
};

}  // namespace

void write_gltf_stream(std::ostream& out, const GltfTake& take) {
  out << kMagic;
  put<std::uint8_t>(out, 0);
  put<std::uint64_t>(out, take.frames);
  put<double>(out, take.frame_time);
  put<double>(out, take.metres_per_unit);
  put_string(out, take.unit_reason);
  out.write(reinterpret_cast<const char*>(take.up.data()), 3 * sizeof(double));
  put<std::uint64_t>(out, take.moving_channels);
  put<std::uint64_t>(out, take.sparse_channels);
  put<std::uint64_t>(out, take.clips.size());
  for (const Clip& c : take.clips) {
    put_string(out, c.name);
    put<std::uint8_t>(out, c.read ? 1 : 0);
  }
  put<std::uint64_t>(out, take.objects.size());
  for (const Object& o : take.objects) {
    put_string(out, o.name);
    put<std::uint64_t>(out, o.parent ? *o.parent : kNoParent);
    put<std::uint8_t>(out, (o.prop ? 1 : 0) | (o.prop_from_file ? 2 : 0));
    put<std::uint64_t>(out, o.zone.size());
    for (const Eigen::Vector3d& p : o.zone) {
      out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
    }
    put<std::uint64_t>(out, o.zone_point_in_parent ? *o.zone_point_in_parent : kNoZonePoint);
    for (const RigidTransform& w : o.world) {
      out.write(reinterpret_cast<const char*>(w.rotation.data()), 9 * sizeof(double));
      out.write(reinterpret_cast<const char*>(w.translation.data()), 3 * sizeof(double));
    }
  }
}

void write_gltf_stream_error(std::ostream& out, const InputError& error) {
  out << kMagic;
  put<std::uint8_t>(out, 1);
  put<std::uint64_t>(out, error.line());
  put_string(out, error.message());
}

GltfTake read_gltf_stream(std::string_view bytes, const std::string& path) {
  Reader in(bytes, path);
  if (!in.magic()) {
    in.fail();
  }
  const auto status = in.get<std::uint8_t>();
  if (status == 1) {
    const auto line = in.get<std::uint64_t>();
    const std::string message = in.string();
    throw InputError(path, static_cast<std::size_t>(line), message);
  }
  if (status != 0) {
    in.fail();
  }
  GltfTake take;
  take.frames = static_cast<std::size_t>(in.get<std::uint64_t>());
  take.frame_time = in.get<double>();
  take.metres_per_unit = in.get<double>();
  take.unit_reason = in.string();
  take.up = {in.get<double>(), in.get<double>(), in.get<double>()};
  if (!(take.metres_per_unit > 0.0) || !std::isfinite(take.metres_per_unit)) {
    in.fail();
  }
  take.moving_channels = static_cast<std::size_t>(in.get<std::uint64_t>());
  take.sparse_channels = static_cast<std::size_t>(in.get<std::uint64_t>());
  if (take.sparse_channels > take.moving_channels) {
    in.fail();
  }
  take.clips.resize(in.count(8 + 1));  // a name's length and the read flag at least
  for (Clip& c : take.clips) {
    c.name = in.string();
    const auto read = in.get<std::uint8_t>();
    if (read > 1) {
      in.fail();
    }
    c.read = read == 1;
  }
  if (take.frames > bytes.size() / kPoseBytes) {
    in.fail();
  }
  const std::size_t pose_bytes = take.frames * kPoseBytes;
  // An object takes at least its name length, parent, prop, zone count, zone point in its
  // parent and poses.
  const std::size_t objects = in.count(8 + 8 + 1 + 8 + 8 + pose_bytes);
  take.objects.resize(objects);
  for (std::size_t k = 0; k < objects; ++k) {
    Object& o = take.objects[k];
    o.name = in.string();
    const auto parent = in.get<std::uint64_t>();
    if (parent != kNoParent) {
      if (parent >= k) {
        in.fail();  // parents come before their children
      }
      o.parent = static_cast<std::size_t>(parent);
    }
    const auto prop = in.get<std::uint8_t>();
    if (prop > 3) {
      in.fail();
    }
    o.prop = (prop & 1) != 0;
    o.prop_from_file = (prop & 2) != 0;
    o.zone.resize(in.count(3 * sizeof(double)));
    for (Eigen::Vector3d& p : o.zone) {
      p = {in.get<double>(), in.get<double>(), in.get<double>()};
    }
    if (o.zone.empty()) {
      in.fail();
    }
    const auto zone_point = in.get<std::uint64_t>();
    if (zone_point != kNoZonePoint) {
      // A point its parent's zone has, after the parent's origin.
      if (!o.parent || zone_point == 0 || zone_point >= take.objects[*o.parent].zone.size()) {
        in.fail();
      }
      o.zone_point_in_parent = static_cast<std::size_t>(zone_point);
    }
    o.world.resize(take.frames);
    for (RigidTransform& w : o.world) {
      for (int i = 0; i < 9; ++i) {
        w.rotation.data()[i] = in.get<double>();
      }
      for (int i = 0; i < 3; ++i) {
        w.translation.data()[i] = in.get<double>();
      }
    }
  }
  if (!in.done()) {
    in.fail();
  }
  return take;
}

}  // namespace stillpoint
