#pragma once
// The take model: objects (skeleton segments and props) with a world pose on every frame.
//
// Frames are 0..frames-1 at `fps`; frame i is at time i / fps seconds. Positions are in the
// file's unit; `metres_per_unit` converts them to metres.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "kernel/constraint.hpp"
#include "kernel/rigid_transform.hpp"
#include "kernel/unit.hpp"

namespace stillpoint {

// One rigid thing that moves: a BVH ROOT or JOINT, or a prop.
struct Object {
  std::string name;                   // unique within the take
  std::optional<std::size_t> parent;  // index into Take::objects; nullopt for a root
  std::size_t file = 0;               // index into Take::files
  // A prop is an object outside any skeleton hierarchy (see mark_props): a root without
  // child joints, or a part of a small articulated object beside a skeleton.
  bool prop = false;
  // `prop` was decided by the reader from the file's own structure (C3D markers and rigid
  // clusters, glTF nodes outside every skin): mark_props leaves it as it is.
  bool prop_from_file = false;
  // World pose W_O(i) for every frame i: object (joint) coordinates to world, file units.
  std::vector<RigidTransform> world;
  // Its translation from its parent is the same on every frame by construction (a BVH joint
  // without position channels), so it is never detached (mark_detached_props).
  bool fixed_offset = false;
  // Zone of interest, in object coordinates and file units: the joint origin (first point),
  // then the rest positions of its child joints and End Sites. It spans the segment from the
  // joint to its children; detection inflates it by a radius. A single point when the
  // object has no children or its children sit on the joint.
  std::vector<Eigen::Vector3d> zone{Eigen::Vector3d::Zero()};
  // The index in its parent's zone of the point it put there (its rest position), when it put
  // one: a prop's point is taken out of its parent's zone again (drop_prop_zone_points).
  std::optional<std::size_t> zone_point_in_parent;
  // Per frame, 1 where the pose was interpolated, not measured: a C3D marker not seen, a
  // cluster with fewer than three of its markers seen (io/c3d_objects.hpp). Empty when every
  // frame is measured (BVH, glTF).
  std::vector<char> filled;

  // How many frames' poses were interpolated.
  std::size_t filled_frames() const {
    return static_cast<std::size_t>(std::count(filled.begin(), filled.end(), 1));
  }
  // Whether frame f's pose was interpolated.
  bool filled_at(std::size_t f) const { return f < filled.size() && filled[f] != 0; }
};

// A force plate's vertical load on every frame of the take (C3D FORCE_PLATFORM and its analog
// channels): an independent contact signal, for validation.
struct ForcePlate {
  std::size_t file = 0;      // index into Take::files
  std::size_t number = 1;    // its number in that file, 1-based
  std::vector<double> load;  // per frame, N: the mean |Fz| over the frame's analog samples

  // Frames [first, last] on which the load exceeds `newtons`, in order.
  std::vector<std::pair<std::size_t, std::size_t>> loaded(double newtons) const;
};

// An animation of a glTF or FBX file (a clip: idle, walk, run) and whether the take was read
// from it. Several clips are read when they key different nodes (a body and its prop).
struct Clip {
  std::size_t file = 0;  // index into Take::files
  std::string name;      // the file's name for it, or "animation N" (1-based) when it has none
  bool read = false;
};

// A gait event a file labels (a C3D file's EVENT group), for reports to set beside the
// events found.
struct LabelledEvent {
  std::size_t file = 0;  // its index in Take::files
  std::string context;   // "Left", "Right", "General"
  std::string label;     // "Foot Strike", "Foot Off"
  double time = 0.0;     // seconds since the capture's start, as the file gives it
  // The take's 0-based frame nearest that time; none when it lies outside the take.
  std::optional<std::size_t> frame;
};

// An FBX file's moving channels (a node's translation, rotation or scale) of which some skip
// frames between their first and last key: Assimp reads FBX curves as their keys joined by
// straight lines (their tangents unread), so between keys the motion read may differ from the
// curves as the file plays them.
struct SparseKeys {
  std::size_t file = 0;      // index into Take::files
  std::size_t channels = 0;  // moving channels read
  std::size_t sparse = 0;    // of them, those skipping frames; more than 0
};

struct Take {
  std::vector<std::string> files;  // as given, in order
  std::size_t frames = 0;
  // Each file's own frame count, in the order of `files`: more than `frames` for a file cut
  // to the take's common first frames (load_take: files a frame or a few apart).
  std::vector<std::size_t> file_frames;
  // The files' own number of frame 0: a C3D file's first frame (its header; frames are
  // numbered from there, often 1) or a TRC file's first Frame#; 0 for BVH and glTF. Frames
  // are 0-based everywhere else.
  std::size_t file_first_frame = 0;
  double frame_time = 0.0;  // seconds, as written in the file(s), or 1 / the rate given
  double fps = 0.0;         // frames per second; see fps_from_frame_time
  // When the rate was given (LoadOptions::fps) in place of the files' own: the first file's
  // own frame time, seconds, as written (which may be any number).
  std::optional<double> file_frame_time;
  // The files state no rate (AMC) and none was given: io's assumed one (kAmcAssumedFps).
  bool frame_rate_assumed = false;
  // The skeleton files (ASF) the AMC files were posed with, each once, in the order used.
  std::vector<std::string> skeleton_files;
  Unit unit = Unit::m;
  double metres_per_unit = 1.0;
  bool unit_guessed = false;
  std::string unit_reason;  // why this unit: "given with --unit" or the guess's explanation
  std::vector<Object> objects;
  // The world's up axis (unit) when a file says so (C3D's POINT:Y_SCREEN); zero when unknown,
  // and reports then infer it from where the feet are.
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  std::vector<ForcePlate> force_plates;
  std::vector<LabelledEvent> labelled_events;  // in file order
  // Every animation of its glTF and FBX files, in file order; empty for BVH and C3D.
  std::vector<Clip> clips;
  // The clip asked for when read (--clip: a name or a 1-based number); empty for the default.
  std::string clip;
  // The FBX files with sparsely keyed channels, in file order; empty when none.
  std::vector<SparseKeys> sparse_keys;

  double duration() const { return frames > 1 ? static_cast<double>(frames - 1) / fps : 0.0; }
  // Whether a file was cut to the take's frames (file_frames).
  bool files_cut() const {
    for (const std::size_t n : file_frames) {
      if (n != frames) {
        return true;
      }
    }
    return false;
  }
};

// 1 / frame_time, snapped to the nearest integer when within a relative 1e-4 of it, so that
// "Frame Time: 0.0333333" gives exactly 30 fps and 0.016667 gives 60; 29.97 stays 29.97.
// frame_time > 0.
double fps_from_frame_time(double frame_time);

// The frame times a take may have, seconds: a million frames per second to one frame an hour.
// Readers reject others, so per-frame tolerances and frame counts of durations stay finite.
constexpr double kMinFrameTime = 1e-6;
constexpr double kMaxFrameTime = 3600.0;

// The largest root hierarchy that is an articulated prop (a box and its lid, a laptop and
// its screen: two or three parts in hand-object datasets), in objects; skeletons have more.
constexpr std::size_t kMaxPropParts = 4;

// Sets `prop` on `objects`, those of one file or of a whole take (parents index into
// `objects` and come before their children): on every object of a root hierarchy that is a
// single object, or that has at most kMaxPropParts objects while another hierarchy has more
// (an articulated prop beside a skeleton or a hand). A skeleton, or a small hierarchy on its
// own, is not a prop. Objects with prop_from_file keep theirs (and still count in the
// hierarchies' sizes).
void mark_props(std::vector<Object>& objects);

// A joint whose offset from its parent changes by more than this fraction of its median
// length over the take is no bone: bones keep their length (position channels on every joint
// repeat the OFFSET), a ball carried in a skeleton's hierarchy does not.
constexpr double kDetachedOffsetChange = 0.2;

// Nor is a joint whose offset changes by at most this fraction of the rig's longest bone (the
// largest shortest offset of a measured joint): that is rounding of a bone of zero length.
constexpr double kDetachedFloor = 0.01;

// Sets `prop` on every object of a subtree of at most kMaxPropParts objects whose root is a
// child object that is detached from its parent (kDetachedOffsetChange, measured on the world
// poses, and by more than kDetachedFloor of the longest bone): a prop written inside a
// skeleton's hierarchy, such as a ball under the hips with channels of its own. A detached joint
// with a larger subtree carries a skeleton (the hips under a ground-level root that stays put) and
// is left alone. Objects with fixed_offset are not measured.
void mark_detached_props(std::vector<Object>& objects);

// Takes out of each object's zone the points that its prop children put there (a ball carried
// in a skeleton's hierarchy is no part of the hand's zone), unless the object is a prop
// itself (a box's lid stays part of the box). Call after the props are marked.
void drop_prop_zone_points(std::vector<Object>& objects);

// Index of the object called `name`, or nullopt.
std::optional<std::size_t> find_object(const Take& take, std::string_view name);

// The name of a reference: its object's, or "world" for nullopt.
std::string reference_name(const Take& take, const std::optional<std::size_t>& reference);

// Indices of the direct children of object `index`, in take order.
std::vector<std::size_t> children_of(const Take& take, std::size_t index);

// Whether frame f's pose of `object` or of `reference` (nullopt: the world, never filled) was
// interpolated, not measured (Object::filled: C3D and TRC gaps).
bool filled_at(const Take& take, std::size_t object, std::optional<std::size_t> reference,
               std::size_t f);

// The frames of c on which the pose of its object or of its reference was interpolated, not
// measured (filled_at).
std::size_t interpolated_frames(const Take& take, const Constraint& c);

}  // namespace stillpoint
