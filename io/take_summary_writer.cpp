#include "io/take_summary_writer.hpp"

#include <cstdio>
#include <iomanip>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/clip_listing.hpp"
#include "io/file_cut_note.hpp"
#include "io/frame_rate_note.hpp"
#include "io/json_text.hpp"
#include "io/plate_contact_match.hpp"
#include "io/report_summary.hpp"
#include "io/sparse_keys_note.hpp"
#include "io/take_json.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {
namespace {

void write_tree(std::ostream& out, const Take& take, std::size_t index, int depth) {
  const Object& o = take.objects[index];
  out << "  " << std::string(static_cast<std::size_t>(2 * depth), ' ') << o.name;
  if (o.prop) {
    out << "  (prop)";
  }
  if (o.filled_frames() != 0) {
    out << "  (" << o.filled_frames() << " of " << take.frames << " frames filled in)";
  }
  out << '\n';
  for (std::size_t c : children_of(take, index)) {
    write_tree(out, take, c, depth + 1);
  }
}

}  // namespace

void write_take_summary_text(std::ostream& out, const Take& take) {
  const auto flags = out.flags();
  out << "take:     ";
  for (std::size_t i = 0; i < take.files.size(); ++i) {
    out << (i ? ", " : "") << take.files[i] << file_cut_note(take, i);
  }
  out << '\n';
  if (!take.skeleton_files.empty()) {
    out << "skeleton: ";
    for (std::size_t i = 0; i < take.skeleton_files.size(); ++i) {
      out << (i ? ", " : "") << take.skeleton_files[i];
    }
    out << '\n';
  }
  out << "frames:   " << take.frames;
  if (take.file_first_frame != 0) {
    out << " (the file numbers them from " << take.file_first_frame << ")";
  }
  out << '\n'
      << "fps:      " << take.fps << " (frame time " << take.frame_time << " s"
      << frame_rate_clause(take) << ")\n"
      << "duration: " << std::fixed << std::setprecision(3) << take.duration() << " s\n";
  out.flags(flags);
  out << "unit:     " << unit_name(take.unit) << " (" << take.metres_per_unit << " m per unit; "
      << (take.unit_guessed ? "guessed: " : "") << take.unit_reason << ")\n";
  const std::vector<std::string> clips = clip_lines(take);
  for (std::size_t i = 0; i < clips.size(); ++i) {
    out << (i ? "          " : "clips:    ") << clips[i] << '\n';
  }
  const std::vector<std::string> sparse = sparse_keys_lines(take);
  for (std::size_t i = 0; i < sparse.size(); ++i) {
    out << (i ? "          " : "keys:     ") << sparse[i] << '\n';
  }
  out << "objects:  " << take.objects.size() << '\n';
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (!take.objects[i].parent) {
      write_tree(out, take, i, 0);
    }
  }
  const std::vector<FootSummary> feet = feet_of(take);
  if (!feet.empty()) {
    out << "feet:     " << feet.size()
        << " (the footprints' feet; --objects feet examines their parts)\n";
  }
  for (const FootSummary& f : feet) {
    out << "  " << f.foot << ':';
    for (std::size_t k = 0; k < f.parts.size(); ++k) {
      out << (k ? ", " : " ") << take.objects[f.parts[k]].name;
    }
    out << '\n';
  }
  if (!take.force_plates.empty()) {
    out << "force plates: " << take.force_plates.size() << '\n';
  }
  for (const ForcePlate& p : take.force_plates) {
    out << "  plate " << p.number;
    if (take.files.size() > 1) {
      out << " of " << take.files[p.file];
    }
    out << ", loaded (over " << kPlateContactNewtons << " N) on frames";
    const auto spans = p.loaded(kPlateContactNewtons);
    for (std::size_t k = 0; k < spans.size(); ++k) {
      out << (k ? ", " : " ") << spans[k].first << '-' << spans[k].second;
    }
    out << (spans.empty() ? " none\n" : "\n");
  }
  if (!take.labelled_events.empty()) {
    out << "labelled events: " << take.labelled_events.size() << '\n';
  }
  for (const LabelledEvent& e : take.labelled_events) {
    char line[64];
    std::snprintf(line, sizeof line, " at %.3f s", e.time);
    out << "  " << replace_control_characters(e.context) << ' '
        << replace_control_characters(e.label) << line;
    if (take.files.size() > 1) {
      out << " in " << take.files[e.file];
    }
    out << (e.frame ? ", frame " + std::to_string(*e.frame) : std::string(", outside the take"))
        << '\n';
  }
}

void write_take_summary_json(std::ostream& out, const Take& take) {
  nlohmann::ordered_json j;
  put_take_frames(j, take);
  j["duration"] = take.duration();
  put_take_unit(j, take);
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const Object& o : take.objects) {
    nlohmann::ordered_json e;
    e["name"] = o.name;
    e["parent"] = o.parent ? nlohmann::ordered_json(take.objects[*o.parent].name)
                           : nlohmann::ordered_json(nullptr);
    e["prop"] = o.prop;
    e["filled_frames"] = o.filled_frames();
    e["file"] = take.files[o.file];
    objects.push_back(std::move(e));
  }
  j["objects"] = std::move(objects);
  nlohmann::ordered_json feet = nlohmann::ordered_json::array();
  for (const FootSummary& f : feet_of(take)) {
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const std::size_t i : f.parts) {
      parts.push_back(take.objects[i].name);
    }
    feet.push_back({{"foot", f.foot}, {"parts", std::move(parts)}});
  }
  j["feet"] = std::move(feet);
  nlohmann::ordered_json plates = nlohmann::ordered_json::array();
  for (const ForcePlate& p : take.force_plates) {
    nlohmann::ordered_json e;
    e["file"] = take.files[p.file];
    e["number"] = p.number;
    e["threshold"] = kPlateContactNewtons;
    e["loaded"] = p.loaded(kPlateContactNewtons);
    plates.push_back(std::move(e));
  }
  j["force_plates"] = std::move(plates);
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const LabelledEvent& e : take.labelled_events) {
    events.push_back(
        {{"file", take.files[e.file]},
         {"context", e.context},
         {"label", e.label},
         {"time", e.time},
         {"frame", e.frame ? nlohmann::ordered_json(*e.frame) : nlohmann::ordered_json(nullptr)}});
  }
  j["labelled_events"] = std::move(events);
  j["clips"] = clips_json(take);
  if (!take.sparse_keys.empty()) {
    j["sparse_keys"] = sparse_keys_json(take);
  }
  out << json_text(j) << '\n';
}

}  // namespace stillpoint
