#include "cli/run.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/batch_command.hpp"
#include "cli/detection_counts.hpp"
#include "cli/detection_options.hpp"
#include "io/c3d_event_writer.hpp"
#include "io/constraint_csv_writer.hpp"
#include "io/contact_comparison.hpp"
#include "io/contact_labels.hpp"
#include "io/detection_writer.hpp"
#include "io/file_bytes.hpp"
#include "io/gait_events_writer.hpp"
#include "io/html_report_writer.hpp"
#include "io/input_error.hpp"
#include "io/report_summary.hpp"
#include "io/take_loader.hpp"
#include "io/take_summary_writer.hpp"
#include "kernel/ascii.hpp"
#include "kernel/parallel_for.hpp"
#include "kernel/unit.hpp"
#include "kernel/worker_pool.hpp"
#include "merge/detect_constraints.hpp"

namespace stillpoint {
namespace {

struct TakeArgs {
  std::vector<std::string> files;
  std::string unit;
  std::string clip;
  std::optional<double> fps;
  std::string format = "text";
  std::string output;
  std::string html;
  std::string c3d_events;   // detect: a copy of the C3D take with the gait events found added
  std::size_t threads = 0;  // 0: all CPUs
};

void add_unit_option(CLI::App& cmd, std::string& unit) {
  cmd.add_option("--unit", unit,
                 "length unit of the files: " + unit_choices() +
                     " (cmu = 1/0.45 inch); guessed from the skeleton's size when absent")
      ->check(CLI::IsMember({"m", "dm", "cm", "mm", "in", "cmu"}));
}

void add_fps_option(CLI::App& cmd, std::optional<double>& fps) {
  cmd.add_option("--fps", fps,
                 "frames per second of the files, in place of the rate they give (for files "
                 "that state a wrong one; frames are timed anew, not resampled)")
      ->check(CLI::Range(1.0 / kMaxFrameTime, 1.0 / kMinFrameTime));
}

void add_clip_option(CLI::App& cmd, std::string& clip) {
  cmd.add_option("--clip", clip,
                 "glTF and FBX: the animation to read, by name or number (from 1), among "
                 "those that key the same nodes (default: the one moving the most nodes); "
                 "`info` lists them");
}

// A count: digits only, within std::size_t (CLI11 converted "-1" to 2^64 - 1, and sscanf's
// %lu too, and saturated numbers too large).
bool parse_count(std::string_view text, std::size_t& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// parse_count as a CLI11 check.
std::string whole_number(const std::string& text) {
  std::size_t value = 0;
  return parse_count(text, value) ? std::string() : "expected a whole number, found '" + text + "'";
}

void add_take_args(CLI::App& cmd, TakeArgs& args) {
  cmd.add_option("files", args.files,
                 "take file(s): BVH, C3D, TRC, AMC (with its ASF), FBX or glTF (.glb, .gltf); "
                 "several files form one take, and a folder stands for the take files in it")
      ->required();
  add_unit_option(cmd, args.unit);
  add_fps_option(cmd, args.fps);
  add_clip_option(cmd, args.clip);
  cmd.add_option("-o,--output", args.output, "write the report to this file instead of stdout");
  cmd.add_option("--threads", args.threads,
                 "at most this many threads for reading and detection (default: the CPUs "
                 "this process may use; short takes use one); the results do not depend on it")
      ->check(whole_number);
}

std::optional<Unit> unit_of(const std::string& name) {
  return name.empty() ? std::nullopt : parse_unit(name);
}

LoadOptions load_options(const TakeArgs& args) {
  LoadOptions o;
  o.unit = unit_of(args.unit);
  o.fps = args.fps;
  o.clip = args.clip;
  o.threads = args.threads;
  return o;
}

// Writes through `write` to `path`, or to `out` when path is empty.
void emit(const std::string& path, std::ostream& out,
          const std::function<void(std::ostream&)>& write) {
  if (path.empty()) {
    write(out);
    return;
  }
  std::ofstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(path, 0, "cannot open for writing");
  }
  write(file);
  if (!file.flush()) {
    throw InputError(path, 0, "write failed");
  }
}

int run_info(const TakeArgs& args, std::ostream& out) {
  const Take take = load_take(args.files, load_options(args));
  stop_workers();  // the last parallel loop is done
  emit(args.output, out, [&](std::ostream& o) {
    if (args.format == "json") {
      write_take_summary_json(o, take);
    } else {
      write_take_summary_text(o, take);
    }
  });
  return kExitOk;
}

// A copy of the take's one C3D file at `path` with the foot strikes and foot offs found
// added to its events (io/c3d_event_writer.hpp): context "Left" or "Right" from the foot's
// name ("General" when it gives no side), label "Foot Strike" or "Foot Off".
void write_c3d_events(const std::string& path, const Take& take,
                      const std::vector<Constraint>& constraints) {
  const std::string& source = take.files.front();
  if (take.files.size() != 1) {
    throw InputError(source, 0,
                     "is one of the take's " + std::to_string(take.files.size()) +
                         " files, expected a take of one C3D file for --c3d-events");
  }
  if (lower_extension(source) != ".c3d") {
    throw InputError(source, 0, "is no C3D file, expected one for --c3d-events");
  }
  std::error_code ec;
  if (std::filesystem::equivalent(source, path, ec)) {
    throw InputError(path, 0, "is the take itself, expected another path for --c3d-events");
  }
  std::vector<C3dEventToWrite> events;
  for (const GaitEvent& e : gait_events(summarize(take, constraints).feet, take.frames)) {
    const char side = name_side(e.foot);  // 'L', 'R' or 0
    events.push_back({side == 'L'   ? "Left"
                      : side == 'R' ? "Right"
                                    : "General",
                      e.strike ? "Foot Strike" : "Foot Off", "stillpoint: " + e.foot, e.frame});
  }
  const std::string written = c3d_with_events(file_bytes(source, "a C3D file"), source, events);
  emit(path, std::cout, [&](std::ostream& o) {
    o.write(written.data(), static_cast<std::streamsize>(written.size()));
  });
}

int run_detect(const TakeArgs& args, const DetectionSettings& given, std::ostream& out) {
  // The detection's threads start while the files are read (kernel/worker_pool.hpp).
  start_workers(thread_count(args.threads) - 1);
  const Take take = load_take(args.files, load_options(args));
  const DetectionSettings settings = settings_for_take(given, take);
  const Detection d = detect_constraints(take, settings, args.threads);
  stop_workers();  // the last parallel loop is done: the workers leave while the reports are
                   // written
  const DetectionCounts counts = detection_counts(d, take);
  if (!args.html.empty()) {
    emit(args.html, out,
         [&](std::ostream& o) { write_html_report(o, take, settings, d.constraints, counts); });
  }
  emit(args.output, out, [&](std::ostream& o) {
    if (args.format == "json") {
      write_detection_json(o, take, settings, d.constraints, counts);
    } else if (args.format == "csv") {
      write_constraints_csv(o, take, d.constraints);
    } else if (args.format == "contacts") {
      write_contact_csv(o, world_contacts(take, d.constraints, d.examined_against_world));
    } else if (args.format == "events") {
      write_gait_events_csv(o, take, gait_events(summarize(take, d.constraints).feet, take.frames));
    } else {
      write_detection_text(o, take, settings, d.constraints, counts);
    }
  });
  // Last: a file it cannot write loses no report.
  if (!args.c3d_events.empty()) {
    write_c3d_events(args.c3d_events, take, d.constraints);
  }
  return kExitOk;
}

struct CompareArgs {
  std::string report;
  std::string labels;
  std::string heuristic;
  std::string format = "text";
  std::string output;
};

int run_compare(const CompareArgs& args, std::ostream& out) {
  const ContactLabels reference = read_report_contacts(args.report);
  ContactLabels labels;
  std::string source = args.labels;  // the file the labels come from
  if (!args.heuristic.empty()) {
    const ReportTake t = read_report_take(args.report);
    LoadOptions load;
    load.unit = unit_of(t.unit);
    load.clip = t.clip;
    labels = heuristic_contacts(load_take(t.files, load), args.heuristic);
    source = t.files.empty() ? args.report : t.files.front();
  } else {
    const std::string& l = args.labels;
    labels = l.size() > 5 && l.substr(l.size() - 5) == ".json" ? read_report_contacts(l)
                                                               : read_contact_csv(l);
  }
  if (labels.frames != reference.frames) {
    throw InputError(source, 0,
                     "has " + std::to_string(labels.frames) + " frames, expected " +
                         std::to_string(reference.frames) + " like the report " + args.report);
  }
  const Comparison c = compare_contacts(reference, labels);
  emit(args.output, out, [&](std::ostream& o) {
    if (args.format == "json") {
      write_comparison_json(o, c);
    } else {
      write_comparison_text(o, c);
    }
  });
  return kExitOk;
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "stillpoint: finds the points, lines and segments that stay still in motion-capture "
      "takes, relative to the world, a bone or a prop (Salvati, Le Callennec and Boulic, 2004)."};
  app.name("stillpoint");
  app.require_subcommand(1);
  app.set_version_flag("--version", "stillpoint 0.1.0");
  app.footer("Exit codes: 0 success, 1 bad input or a failed take, 2 bad usage.");
  // Only the command asked for is built when the first argument names one (its options, their
  // checks and texts cost 0.1 to 0.2 ms of each run to build for all four);
  // all of them otherwise, for the overall help and the errors.
  constexpr std::string_view kCommands[] = {"info", "detect", "compare", "batch"};
  const std::string_view first = argc > 1 ? argv[1] : "";
  const bool every =
      std::find(std::begin(kCommands), std::end(kCommands), first) == std::end(kCommands);
  const auto wanted = [&](std::string_view command) { return every || first == command; };

  TakeArgs info_args;
  CLI::App* info = nullptr;
  if (wanted("info")) {
    info = app.add_subcommand("info",
                              "print a take's objects, hierarchy, frames, fps, "
                              "duration and unit");
    add_take_args(*info, info_args);
    info->add_option("--format", info_args.format, "text (default) or json")
        ->check(CLI::IsMember({"text", "json"}));
    info->footer(
        "Examples:\n"
        "  stillpoint info walk.bvh\n"
        "  stillpoint info --format json --unit cm walk.bvh\n"
        "  stillpoint info mug_object.bvh leftHand.bvh rightHand.bvh");
  }

  TakeArgs detect_args;
  DetectionOptions detect_options;
  CLI::App* detect = nullptr;
  if (wanted("detect")) {
    detect = app.add_subcommand("detect", "find the geometric constraints of a take");
    add_take_args(*detect, detect_args);
    detect
        ->add_option("--format", detect_args.format,
                     "text (default), json, csv (a row per constraint), contacts (a row per "
                     "frame, a 0/1 column per object examined against the world: the labels "
                     "compare reads) or events (a row per foot strike and foot off)")
        ->check(CLI::IsMember({"text", "json", "csv", "contacts", "events"}));
    detect->add_option("--html", detect_args.html,
                       "also write a self-contained HTML report (timeline, top view) to this file");
    detect->add_option("--c3d-events", detect_args.c3d_events,
                       "also write a copy of the C3D take with the foot strikes and foot offs "
                       "found added to its events (Left/Right \"Foot Strike\", \"Foot Off\"), for "
                       "Nexus, Visual3D or Mokka");
    add_detection_options(*detect, detect_options);
    detect->footer(
        "Examples:\n"
        "  stillpoint detect walk.bvh\n"
        "  stillpoint detect --unit cm --format json -o walk.json --html walk.html walk.bvh\n"
        "  stillpoint detect --references world,Ball --objects RightHand,Ball dance.bvh\n"
        "  stillpoint detect --references all --drift-tolerance 0.01 take.bvh\n"
        "  stillpoint detect --references world --format csv trial.c3d\n"
        "  stillpoint detect --objects feet --format contacts -o contacts.csv walk.bvh\n"
        "  stillpoint detect --format events trial.c3d\n"
        "  stillpoint detect --c3d-events trial_events.c3d trial.c3d");
  }

  CompareArgs compare_args;
  CLI::App* compare = nullptr;
  if (wanted("compare")) {
    compare = app.add_subcommand("compare",
                                 "how another detector's contacts agree with a stillpoint report");
    compare->add_option("report", compare_args.report, "a stillpoint JSON report")->required();
    compare->add_option("labels", compare_args.labels,
                        "per-frame labels: CSV frame,NAME1,NAME2,... of 0/1, or a stillpoint JSON");
    compare
        ->add_option("--heuristic", compare_args.heuristic,
                     "instead of labels, run a built-in heuristic on the report's take: "
                     "lafan1, humanml3d or humor")
        ->check(CLI::IsMember(heuristic_names()));
    compare->add_option("--format", compare_args.format, "text (default) or json")
        ->check(CLI::IsMember({"text", "json"}));
    compare->add_option("-o,--output", compare_args.output, "write to this file instead of stdout");
    compare->footer(
        "stillpoint is the reference: a segment is in contact on a frame when a constraint\n"
        "against the world covers it. Errors are labels minus reference, in frames and ms.\n"
        "Examples:\n"
        "  stillpoint detect --format json -o walk.json walk.bvh\n"
        "  stillpoint compare walk.json contacts.csv\n"
        "  stillpoint compare walk.json --heuristic lafan1 --format json");
  }

  BatchOptions batch_options;
  DetectionOptions batch_detection;
  std::string batch_unit;
  std::string shard;
  bool one_file_per_take = false;
  CLI::App* batch = nullptr;
  if (wanted("batch")) {
    batch = app.add_subcommand(
        "batch", "detect every take of folders or files in parallel, one JSON line per take");
    batch
        ->add_option("inputs", batch_options.inputs,
                     "take files and folders (searched recursively for .bvh, .c3d, .trc, .amc, "
                     ".fbx, .glb, .gltf)")
        ->required();
    batch->add_option("-o,--output", batch_options.output, "JSON Lines output (default stdout)");
    batch->add_option("-j,--jobs", batch_options.jobs, "parallel takes (default: all cores)")
        ->check(whole_number);
    batch->add_option("--shard", shard,
                      "K/N: only the takes i with i mod N = K (K from 0), for job arrays");
    batch->add_flag("--one-file-per-take", one_file_per_take,
                    "every file a take of its own (default: a prop's BVH file joins the hand or "
                    "body files of its folder with its frame count)");
    add_unit_option(*batch, batch_unit);
    add_fps_option(*batch, batch_options.fps);
    add_clip_option(*batch, batch_options.clip);
    batch->add_flag("--every-clip", batch_options.every_clip,
                    "glTF and FBX: every clip a take of its own, one line each (the take as read, "
                    "then with --clip N for each clip it left out)");
    add_detection_options(*batch, batch_detection);
    batch->footer(
        "A prop in a BVH file of its own (a mug, a ball) is one take with the BVH files of its\n"
        "folder that have its frame count and rate (the hands), those whose names share the\n"
        "longest beginning with its name. A take that fails gives an error line\n"
        "{\"file\": ..., \"error\": ...}; the others are kept, and the exit code is 1.\n"
        "Examples:\n"
        "  stillpoint batch mocap/ -o results.jsonl --jobs 8\n"
        "  stillpoint batch --objects feet mocap/ -o feet.jsonl\n"
        "  stillpoint batch mocap/ -o part$SLURM_ARRAY_TASK_ID.jsonl \\\n"
        "      --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\n");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // One line, as every other error: CLI11's message, then where the usage is told.
    std::string command = "stillpoint";
    for (const CLI::App* sub : app.get_subcommands()) {
      command += " " + sub->get_name();
    }
    if (app.get_subcommands().empty() && (first.empty() || first[0] != '-')) {
      err << "stillpoint: error: "
          << (first.empty() ? std::string("no command") : "unknown command " + quote_bytes(first))
          << ", expected info, detect, compare or batch; see stillpoint --help\n";
    } else {
      err << "stillpoint: error: " << replace_control_characters(e.what()) << "; see " << command
          << " --help\n";
    }
    return kExitUsage;
  }

  try {
    if (info != nullptr && *info) {
      return run_info(info_args, out);
    }
    if (detect != nullptr && *detect) {
      if (!finish_detection_options(detect_options, err)) {
        return kExitUsage;
      }
      return run_detect(detect_args, detect_options.settings, out);
    }
    if (compare != nullptr && *compare) {
      if (compare_args.labels.empty() == compare_args.heuristic.empty()) {
        err << "stillpoint: error: compare takes LABELS or --heuristic, one of them\n";
        return kExitUsage;
      }
      return run_compare(compare_args, out);
    }
    if (batch != nullptr && *batch) {
      if (!finish_detection_options(batch_detection, err)) {
        return kExitUsage;
      }
      batch_options.settings = batch_detection.settings;
      batch_options.unit = unit_of(batch_unit);
      batch_options.group_files = !one_file_per_take;
      if (!shard.empty()) {
        const std::size_t slash = shard.find('/');
        std::size_t k = 0, n = 0;
        if (slash == std::string::npos ||
            !parse_count(std::string_view(shard).substr(0, slash), k) ||
            !parse_count(std::string_view(shard).substr(slash + 1), n) || n == 0 || k >= n) {
          err << "stillpoint: error: --shard " << shard << ": expected K/N with 0 <= K < N\n";
          return kExitUsage;
        }
        batch_options.shard = k;
        batch_options.shards = n;
      }
      return run_batch(batch_options, out, err, &err == &std::cerr && isatty(STDERR_FILENO));
    }
  } catch (const InputError& e) {
    err << "stillpoint: error: " << e.what() << '\n';
    return kExitInputError;
  } catch (const std::invalid_argument& e) {
    err << "stillpoint: error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    err << "stillpoint: error: out of memory\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    // More pairs than one run examines (std::length_error, object_pair.hpp), and whatever
    // escaped the readers' own checks (a library's exception on an input they let through):
    // one line and exit 1, never an abort.
    err << "stillpoint: error: " << e.what() << '\n';
    return kExitInputError;
  }
  return kExitUsage;
}

}  // namespace stillpoint
