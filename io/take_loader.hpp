#pragma once
// Loading one take from one or several files that share a frame clock.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/take.hpp"
#include "kernel/unit.hpp"

namespace stillpoint {

struct LoadOptions {
  // The files' length unit; guessed from the skeleton (guess_unit) when absent.
  std::optional<Unit> unit;
  // Frames per second of every file, in place of the rate the files give (a BVH Frame Time, a
  // C3D or TRC rate, the grid of glTF and FBX key times): for files that state a wrong one
  // (converters that write 120 fps for a 60 fps capture). Frames are not resampled, only timed
  // anew; a C3D file's labelled events keep the frames of their times at the file's own rate.
  // Must be within 1 / kMaxFrameTime and 1 / kMinFrameTime.
  std::optional<double> fps{};
  // Threads for reading and posing large BVH files (0: one per CPU); results do not depend
  // on it.
  std::size_t threads = 0;
  // glTF and FBX files: the animation to read, by name or 1-based number, among those that
  // key the same nodes (read_gltf); empty for the one moving the most nodes. A take with no
  // glTF or FBX file is an error then.
  std::string clip{};
};

// The extensions of the files load_take reads, lower case, in the order messages list them.
inline constexpr std::array<std::string_view, 7> kTakeExtensions = {".bvh", ".c3d", ".trc", ".amc",
                                                                    ".fbx", ".glb", ".gltf"};

// Whether `path` names a file load_take reads, by its extension (kTakeExtensions, in any case).
bool is_take_file(const std::string& path);

// The file types stillpoint reads, for messages: ".bvh, .c3d, ... or .gltf".
std::string take_file_types();

// Whether two frame times (seconds) are one clock: they snap to the same whole rate (files
// written with different precision: 0.0083333 and 0.008333334 are both 120 fps) or agree to
// a relative 1e-6 (other rates, 29.97 fps say).
bool same_frame_rate(double a, double b);

// Whether files of `a` and `b` frames can be one take's: the same count, or the shorter
// missing at most kTakeLengthSlackPercent % of the longer's frames (exporters end the files
// of one take a frame or a few apart: an inclusive or an exclusive last frame, a prop
// exported on its own). One frame apart from 100 frames on; a file of no frames only beside
// others of none.
constexpr std::size_t kTakeLengthSlackPercent = 1;
bool same_take_length(std::size_t a, std::size_t b);

// Reads every file (BVH: *.bvh; C3D: *.c3d; TRC: *.trc; AMC: *.amc; glTF: *.glb, *.gltf; FBX:
// *.fbx) and joins them into one take. Its unit: options.unit when given (for every file); else the
// first that its C3D, TRC (Units), glTF (metres) and FBX (UnitScaleFactor) files declare, the
// positions and zones of the files declaring another converted to it, and those of BVH files too
// when their own skeletons (guess_unit over the BVH files alone) would be over 3 times too large or
// too small in it (then they are in the unit guess_unit finds; a BVH file with only props is taken
// to be in the declared unit); else guessed from the skeleton (BVH). Its up axis: the first that a
// C3D or FBX file declares. Its rate: options.fps when given (Take::file_frame_time keeps the first
// file's own); otherwise all files must have the same frame rate (frame times that snap to the same
// whole rate, or differ by at most a relative 1e-6) and frame counts that are one take's
// (same_take_length, between the shortest and the longest); otherwise InputError names the file
// that differs. The take is then the files' common first frames: the longer files are cut
// (Take::file_frames says by how much). Objects keep file order. A name used in more than one file
// is prefixed, in every file that uses it, with the file's stem and a colon ("leftHand:WRIST"); a
// name repeated inside one file gets
// "#2",
// "#3"... Props are marked over the whole take (mark_props): an articulated object in a file
// of its own (a laptop's base and screen) is a prop beside the hands or the body of the other
// files. Throws InputError for unreadable or malformed files.
// A folder among `paths` stands for the take files directly in it (is_take_file),
// in sorted order: ManipNet's folder per take holds the mug and the two hands.
Take load_take(const std::vector<std::string>& paths, const LoadOptions& options = {});

// The rate of AMC files, which state none: the CMU database's (LoadOptions::fps gives another).
inline constexpr double kAmcAssumedFps = 120.0;

// The take files (is_take_file) in `folder`, and with `recursive` in the folders under it,
// sorted. Throws InputError when it cannot be listed.
std::vector<std::string> take_files_in(const std::string& folder, bool recursive);

// `inputs` with each folder replaced by the take files directly in it, sorted. Throws
// InputError for a folder that cannot be listed or holds none, and for a file given twice
// (by the same or another path, or also through its folder).
std::vector<std::string> take_files(const std::vector<std::string>& inputs);

}  // namespace stillpoint
