#pragma once
// The contents of one BVH file, as written: hierarchy and motion channels, double precision.
//
// Hand-written rather than read through Assimp: Assimp parses BVH into single-precision keys
// and drops constant channels, and stillpoint's exact predicates need the file's doubles.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "kernel/uninitialized_allocator.hpp"

namespace stillpoint {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

inline bool is_position(BvhChannel c) {
  return c == BvhChannel::Xposition || c == BvhChannel::Yposition || c == BvhChannel::Zposition;
}

struct BvhJoint {
  std::string name;
  std::optional<std::size_t> parent;       // index into BvhFile::joints; nullopt for a ROOT
  Eigen::Vector3d offset{0.0, 0.0, 0.0};   // in the parent's coordinates, file units
  std::vector<BvhChannel> channels;        // in file order
  std::size_t first_channel = 0;           // column of channels[0] in a frame's values
  std::vector<Eigen::Vector3d> end_sites;  // End Site offsets, in this joint's coordinates
  std::size_t line = 0;                    // line of its ROOT/JOINT keyword
};

struct BvhFile {
  std::string path;
  std::vector<BvhJoint> joints;   // depth-first, in file order; every ROOT starts a tree
  std::size_t channel_count = 0;  // values per frame
  std::size_t frames = 0;
  // Seconds, from kMinFrameTime to kMaxFrameTime; with the rate given to the reader, any
  // number that is not negative (0 included), as written.
  double frame_time = 0.0;
  // frames x channel_count, row-major; rotations in degrees. Filled in parallel slices.
  std::vector<double, UninitializedAllocator<double>> values;

  const double* frame(std::size_t i) const { return values.data() + i * channel_count; }
};

// Limits that keep malformed input from exhausting the stack or memory, or from overflowing
// the poses and the predicates' arithmetic: OFFSET coordinates and position channels are at
// most kMaxCoordinate in magnitude (io/coordinate_limit.hpp);
// angles may be any finite number of degrees.
constexpr std::size_t kBvhMaxDepth = 256;

// Parses BVH text. `path` is used in error messages only. Throws InputError naming the path,
// the line and what was expected. Accepts LF, CRLF and CR alone (line numbers then count
// CRs), tabs, keywords and channel names in any case, several ROOTs, End Sites, position
// channels on any joint and any rotation order. Large motion data is read on up to
// `threads` threads (0: one per CPU); the result and the errors do not depend on it.
// `rate_given`: the caller times the frames (--fps), so the Frame Time need not be a rate.
BvhFile parse_bvh(std::string_view text, const std::string& path, std::size_t threads = 0,
                  bool rate_given = false);

// Reads and parses a BVH file. Throws InputError when it cannot be read or is malformed.
BvhFile read_bvh(const std::string& path, std::size_t threads = 0, bool rate_given = false);

// The hierarchy, frame count and frame time of a BVH file, without its motion data (values
// empty; reads the first 64 KiB, or the whole file when its header is longer). Throws
// InputError as read_bvh does for a malformed header; defects of the motion data are not
// seen.
BvhFile read_bvh_header(const std::string& path, bool rate_given = false);

}  // namespace stillpoint
