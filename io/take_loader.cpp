#include "io/take_loader.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <utility>

#include "io/acclaim_file.hpp"
#include "io/acclaim_objects.hpp"
#include "io/bvh_file.hpp"
#include "io/bvh_kinematics.hpp"
#include "io/c3d_file.hpp"
#include "io/c3d_objects.hpp"
#include "io/gltf_reader.hpp"
#include "io/input_error.hpp"
#include "io/trc_parser.hpp"
#include "kernel/ascii.hpp"
#include "kernel/unit_guess.hpp"

namespace stillpoint {
namespace {

std::string describe(std::size_t frames, double frame_time) {
  std::ostringstream s;
  s << frames << " frames at " << frame_time << " s per frame";
  return s.str();
}

std::string describe_frame_time_range() {
  std::ostringstream s;
  s << kMinFrameTime << " to " << kMaxFrameTime << " s per frame";
  return s.str();
}

}  // namespace

bool is_take_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  return std::find(kTakeExtensions.begin(), kTakeExtensions.end(), ext) != kTakeExtensions.end();
}

std::string take_file_types() {
  std::string out;
  for (std::size_t k = 0; k < kTakeExtensions.size(); ++k) {
    out += k == 0 ? "" : k + 1 == kTakeExtensions.size() ? " or " : ", ";
    out += kTakeExtensions[k];
  }
  return out;
}

bool same_frame_rate(double a, double b) {
  return fps_from_frame_time(a) == fps_from_frame_time(b) || std::abs(a - b) <= 1e-6 * a;
}

bool same_take_length(std::size_t a, std::size_t b) {
  const std::size_t lo = std::min(a, b);
  const std::size_t hi = std::max(a, b);
  return lo == hi || (lo > 0 && (hi - lo) * 100 <= hi * kTakeLengthSlackPercent);
}

namespace {

template <class Iterator>
std::vector<std::string> take_files_listed(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = Iterator(folder, ec); !ec && it != Iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) && is_take_file(it->path().string())) {
      out.push_back(it->path().string());
    }
  }
  if (ec) {
    throw InputError(folder, 0, "cannot list: " + ec.message());
  }
  return out;
}

}  // namespace

std::vector<std::string> take_files_in(const std::string& folder, bool recursive) {
  std::vector<std::string> out =
      recursive ? take_files_listed<std::filesystem::recursive_directory_iterator>(folder)
                : take_files_listed<std::filesystem::directory_iterator>(folder);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> take_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> paths;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(in, ec)) {
      paths.push_back(in);
      continue;
    }
    const std::vector<std::string> inside = take_files_in(in, false);
    if (inside.empty()) {
      throw InputError(in, 0,
                       "is a folder without " + take_file_types() + " files, expected a take");
    }
    paths.insert(paths.end(), inside.begin(), inside.end());
  }
  // One file twice would be two copies of each object in the take (`Hips`, `Hips#2`).
  std::map<std::string, std::string> given;  // canonical path -> as given
  for (const std::string& path : paths) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    const auto [at, fresh] = given.emplace(ec ? path : canonical.string(), path);
    if (!fresh) {
      throw InputError(
          path, 0,
          at->second == path
              ? std::string("is given twice, expected each take file once")
              : "is the file also given as " + at->second + ", expected each take file once");
    }
  }
  return paths;
}

Take load_take(const std::vector<std::string>& inputs, const LoadOptions& options) {
  std::vector<std::string> paths = take_files(inputs);
  // ASF skeletons given with AMC motions are theirs, each AMC's chosen by asf_for (two
  // subjects' skeletons for a take of both); without, each finds its own (asf_beside).
  std::vector<std::string> skeletons;
  for (auto it = paths.begin(); it != paths.end();) {
    if (lower_extension(*it) != ".asf") {
      ++it;
      continue;
    }
    skeletons.push_back(*it);
    it = paths.erase(it);
  }
  if (!skeletons.empty() && std::none_of(paths.begin(), paths.end(), [](const std::string& p) {
        return lower_extension(p) == ".amc";
      })) {
    throw InputError(skeletons[0], 0, "is an ASF skeleton, expected an AMC motion file with it");
  }
  for (const std::string& p : paths) {
    if (!skeletons.empty() && lower_extension(p) == ".amc" && !asf_for(p, skeletons)) {
      throw InputError(p, 0,
                       "has no skeleton among the ASF files given, expected the only one in its "
                       "folder, or " +
                           std::filesystem::path(p).stem().string() +
                           "'s subject's (131.asf for 131_01.amc)");
    }
  }
  for (const std::string& s : skeletons) {
    if (std::none_of(paths.begin(), paths.end(), [&](const std::string& p) {
          return lower_extension(p) == ".amc" && asf_for(p, skeletons) == s;
        })) {
      throw InputError(s, 0,
                       "is an ASF skeleton that no AMC file given takes, expected one in the same "
                       "folder as its AMC files, or named after their subject (131.asf for "
                       "131_01.amc)");
    }
  }
  if (paths.empty()) {
    throw InputError("(no file)", 0, "expected at least one take file");
  }
  std::vector<std::vector<Object>> per_file;
  Take take;
  // The unit each file declares (C3D POINT:UNITS, glTF metres, FBX UnitScaleFactor); BVH
  // files declare none. The unit of the first file that declares one is the take's, and the
  // other files are converted to it. --unit overrides them all.
  struct DeclaredUnit {
    Unit unit;
    std::string reason;
  };
  std::optional<DeclaredUnit> declared;
  std::vector<std::optional<Unit>> file_unit(paths.size());
  std::vector<std::size_t> bvh_files;
  const auto declare = [&](std::size_t f, Unit unit, std::string reason) {
    file_unit[f] = unit;
    if (!declared) {
      declared = DeclaredUnit{unit, std::move(reason)};
    }
  };
  // A unit that `file` declares as metres per unit (glTF metres, an ASF's :units length).
  const auto declare_metres = [&](std::size_t f, const std::string& file, double metres,
                                  std::string reason) {
    const std::optional<Unit> unit = unit_of_metres(metres);
    if (!unit) {
      throw InputError(file, 0,
                       "its unit (" + reason + ") is none of " + unit_choices() +
                           ", expected one of them (or give --unit)");
    }
    declare(f, *unit, std::move(reason));
  };
  std::size_t longest = 0;  // the longest file's frames; take.frames is the shortest's
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const std::string& path = paths[f];
    const std::string ext = lower_extension(path);
    std::size_t frames = 0;
    double frame_time = 0.0;
    bool rate_stated = true;  // AMC files state none
    // A reader's own checks throw InputError. Anything else a reader lets escape (a library's
    // exception on input they let through) is still this file's error, one line naming it.
    try {
      if (ext == ".bvh") {
        const BvhFile bvh = read_bvh(path, options.threads, options.fps.has_value());
        bvh_files.push_back(f);
        frames = bvh.frames;
        frame_time = bvh.frame_time;
        per_file.push_back(bvh_objects(bvh, f, options.threads));
      } else if (ext == ".glb" || ext == ".gltf" || ext == ".fbx") {
        GltfTake gltf = read_gltf(path, f, options.clip);
        take.clips.insert(take.clips.end(), gltf.clips.begin(), gltf.clips.end());
        frames = gltf.frames;
        frame_time = gltf.frame_time;
        per_file.push_back(std::move(gltf.objects));
        if (gltf.sparse_channels > 0) {
          take.sparse_keys.push_back({f, gltf.moving_channels, gltf.sparse_channels});
        }
        if (!options.unit) {
          declare_metres(f, path, gltf.metres_per_unit, gltf.unit_reason);
        }
        if (take.up.isZero()) {
          take.up = gltf.up;
        }
      } else if (ext == ".amc") {
        const std::optional<std::string> asf =
            skeletons.empty() ? asf_beside(path) : asf_for(path, skeletons);
        if (!asf) {
          throw InputError(path, 0,
                           "has no skeleton beside it, expected the ASF file of its folder (the "
                           "only one, or " +
                               std::filesystem::path(path).stem().string() +
                               "'s subject's: 131.asf for 131_01.amc) or one given with it");
        }
        const AsfSkeleton asf_skeleton = read_asf(*asf);
        if (std::find(take.skeleton_files.begin(), take.skeleton_files.end(), *asf) ==
            take.skeleton_files.end()) {
          take.skeleton_files.push_back(*asf);
        }
        const AmcMotion motion = read_amc(path, asf_skeleton);
        frames = motion.frames;
        frame_time = 1.0 / kAmcAssumedFps;
        rate_stated = false;
        per_file.push_back(acclaim_objects(asf_skeleton, motion, f));
        if (!options.unit) {
          std::ostringstream reason;
          reason << "ASF :units length " << asf_skeleton.length_unit << ", 1/"
                 << asf_skeleton.length_unit << " inch";
          declare_metres(f, *asf, 0.0254 / asf_skeleton.length_unit, reason.str());
        }
        if (f == 0) {
          take.file_first_frame = motion.first_frame;
        }
      } else if (ext == ".c3d" || ext == ".trc") {
        // A TRC file reads into a C3D file's form: markers, rate, unit, first frame.
        const bool trc = ext == ".trc";
        C3dFile c3d =
            trc ? read_trc(path, options.fps.has_value()) : read_c3d(path, options.fps.has_value());
        const char* unit_field = trc ? "the TRC header's Units" : "POINT:UNITS";
        const std::optional<Unit> unit =
            options.unit ? options.unit : parse_declared_unit(c3d.units);
        if (!unit) {
          throw InputError(path, 0,
                           std::string(unit_field) + " is '" + c3d.units + "', expected one of " +
                               unit_choices() + " (or give --unit)");
        }
        if (!options.unit) {
          declare(f, *unit, trc ? "Units of the TRC file" : "POINT:UNITS of the C3D file");
        }
        frames = c3d.frames;
        frame_time = c3d.rate > 0.0 ? 1.0 / c3d.rate : 0.0;  // 0: a rate given as unknown
        per_file.push_back(c3d_objects(c3d, f, metres_per_unit(*unit)));
        if (per_file.back().empty()) {
          throw InputError(path, 0,
                           trc ? "no markers, expected 3D points seen on some frame"
                               : "no markers, expected 3D points seen on some frame that are not "
                                 "model outputs (POINT:ANGLES, FORCES...)");
        }
        for (std::size_t k = 0; k < c3d.plate_loads.size(); ++k) {
          take.force_plates.push_back({f, c3d.plate_numbers[k], std::move(c3d.plate_loads[k])});
        }
        // C3D times count from the capture's frame 1 (the file's frames are numbered from
        // first_frame), at the file's rate, or at --fps when the file gives 0.
        const double event_rate = c3d.rate > 0.0 ? c3d.rate : options.fps.value_or(0.0);
        for (const C3dEvent& e : c3d.events) {
          const double file_frame = std::round(e.time * event_rate) + 1.0;
          const double row = file_frame - static_cast<double>(c3d.first_frame);
          take.labelled_events.push_back(
              {f, e.context, e.label, e.time,
               row >= 0.0 && row < static_cast<double>(c3d.frames)
                   ? std::optional<std::size_t>(static_cast<std::size_t>(row))
                   : std::nullopt});
        }
        if (f == 0) {
          take.file_first_frame = c3d.first_frame;
        }
        if (take.up.isZero()) {
          take.up = Eigen::Vector3d(c3d.up[0], c3d.up[1], c3d.up[2]);
        }
      } else {
        throw InputError(path, 0,
                         "unsupported file type '" + ext + "', expected " + take_file_types());
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path, 0, std::string("cannot be read (") + e.what() + ")");
    }
    if (options.fps) {
      if (f == 0 && rate_stated) {
        take.file_frame_time = frame_time;
      }
      frame_time = 1.0 / *options.fps;
    } else if (!rate_stated) {
      take.frame_rate_assumed = true;
    }
    if (!(frame_time >= kMinFrameTime && frame_time <= kMaxFrameTime)) {
      throw InputError(
          path, 0,
          "has " + describe(frames, frame_time) + ", expected " + describe_frame_time_range());
    }
    if (f == 0) {
      take.frames = frames;
      take.frame_time = frame_time;
    } else if (!same_take_length(std::min(take.frames, frames), std::max(longest, frames)) ||
               !same_frame_rate(frame_time, take.frame_time)) {
      // The frame counts that keep every file within the slack of the others.
      const std::size_t fewest = longest - longest * kTakeLengthSlackPercent / 100;
      const std::size_t most = take.frames * 100 / (100 - kTakeLengthSlackPercent);
      throw InputError(path, 0,
                       "has " + describe(frames, frame_time) + ", expected " +
                           (fewest == most ? std::string() : std::to_string(fewest) + " to ") +
                           describe(most, take.frame_time) + " like " +
                           (f == 1 ? paths[0] : "the take's other files") +
                           ": the files of one take share frame time, and frame count to within " +
                           std::to_string(kTakeLengthSlackPercent) + " %" +
                           (paths.size() != inputs.size() || paths[0] != inputs[0]
                                ? std::string(" (a folder of several takes: stillpoint batch)")
                                : std::string()));
    }
    take.files.push_back(path);
    take.file_frames.push_back(frames);
    take.frames = std::min(take.frames, frames);
    longest = std::max(longest, frames);
  }
  // The common first frames (same_take_length).
  for (std::size_t f = 0; f < per_file.size(); ++f) {
    if (take.file_frames[f] == take.frames) {
      continue;
    }
    for (Object& o : per_file[f]) {
      o.world.resize(std::min(o.world.size(), take.frames));
      o.filled.resize(std::min(o.filled.size(), take.frames));
    }
    for (ForcePlate& p : take.force_plates) {
      if (p.file == f) {
        p.load.resize(std::min(p.load.size(), take.frames));
      }
    }
    for (LabelledEvent& e : take.labelled_events) {
      if (e.file == f && e.frame && *e.frame >= take.frames) {
        e.frame.reset();
      }
    }
  }
  if (!options.clip.empty() && take.clips.empty()) {
    throw InputError(paths[0], 0,
                     "has no animation clips, expected a glTF or FBX file for --clip (BVH, C3D "
                     "and TRC files hold one take each)");
  }
  take.clip = options.clip;
  take.fps = fps_from_frame_time(take.frame_time);

  // Names used by more than one file take the file stem as a prefix.
  std::map<std::string, std::vector<std::size_t>> files_using;
  for (std::size_t f = 0; f < per_file.size(); ++f) {
    for (const Object& o : per_file[f]) {
      auto& v = files_using[o.name];
      if (v.empty() || v.back() != f) {
        v.push_back(f);
      }
    }
  }
  std::map<std::string, int> seen;
  for (std::size_t f = 0; f < per_file.size(); ++f) {
    const std::size_t base = take.objects.size();
    const std::string stem = std::filesystem::path(paths[f]).stem().string();
    for (Object& o : per_file[f]) {
      if (files_using[o.name].size() > 1) {
        o.name = stem + ":" + o.name;
      }
      const int n = ++seen[o.name];
      if (n > 1) {
        o.name += "#" + std::to_string(n);
      }
      if (o.parent) {
        *o.parent += base;
      }
      take.objects.push_back(std::move(o));
    }
  }
  // Each file marked its own; a small hierarchy alone in its file is a prop only beside the
  // larger hierarchies of the others. Props the files decided themselves (C3D clusters, glTF
  // nodes outside the skins) stay.
  mark_props(take.objects);
  mark_detached_props(take.objects);
  drop_prop_zone_points(take.objects);

  if (options.unit) {
    take.unit = *options.unit;
    take.unit_guessed = false;
    take.unit_reason = "given with --unit";
  } else if (declared) {
    take.unit = declared->unit;
    take.unit_guessed = false;
    take.unit_reason = declared->reason;
    // Positions of file f from `unit` to the take's unit.
    const auto convert = [&](std::size_t f, Unit unit) {
      const double k = metres_per_unit(unit) / metres_per_unit(take.unit);
      for (Object& o : take.objects) {
        if (o.file == f) {
          for (RigidTransform& w : o.world) {
            w.translation *= k;
          }
          for (Eigen::Vector3d& p : o.zone) {
            p *= k;
          }
        }
      }
    };
    for (std::size_t f = 0; f < paths.size(); ++f) {
      if (file_unit[f] && *file_unit[f] != take.unit) {
        convert(f, *file_unit[f]);
        take.unit_reason += "; " + paths[f] + " declares " + std::string(unit_name(*file_unit[f])) +
                            ", converted to " + std::string(unit_name(take.unit));
      }
    }
    // BVH files declare no unit: taken to be in the declared one, unless their own skeleton
    // would then be more than kImplausible times too large or too small (a body in
    // centimetres beside a glTF prop in metres): then in the unit it measures in. A prop alone
    // in its BVH file has no skeleton to measure.
    constexpr double kImplausible = 3.0;
    if (!bvh_files.empty()) {
      const UnitGuess guess = guess_unit(take, bvh_files);
      if (guess.measured && guess.unit != take.unit && guess.misfit(take.unit) > kImplausible) {
        for (const std::size_t f : bvh_files) {
          convert(f, guess.unit);
        }
        take.unit_guessed = true;
        take.unit_reason += "; the BVH files, which declare no unit, guessed: " + guess.reason +
                            "; converted to " + std::string(unit_name(take.unit));
      } else if (!guess.measured) {
        take.unit_reason +=
            "; the BVH files declare no unit and hold no skeleton to measure: "
            "taken to be in " +
            std::string(unit_name(take.unit));
      }
    }
  } else {
    const UnitGuess guess = guess_unit(take);
    take.unit = guess.unit;
    take.unit_guessed = true;
    take.unit_reason = guess.reason;
  }
  take.metres_per_unit = metres_per_unit(take.unit);
  return take;
}

}  // namespace stillpoint
