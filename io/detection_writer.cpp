#include "io/detection_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "io/clip_listing.hpp"
#include "io/file_cut_note.hpp"
#include "io/frame_rate_note.hpp"
#include "io/gait_events_writer.hpp"
#include "io/json_text.hpp"
#include "io/labelled_event_match.hpp"
#include "io/plate_contact_match.hpp"
#include "io/report_summary.hpp"
#include "io/sparse_keys_note.hpp"
#include "io/take_json.hpp"
#include "io/text_format.hpp"

namespace stillpoint {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

Json parameters(const DetectionSettings& s) {
  Json p;
  p["speed_tolerance"] = s.speed_tolerance;
  p["adapt_to_noise"] = s.adapt_to_noise;
  p["drift_tolerance"] = s.drift_tolerance;
  p["creep_speed"] = s.creep_speed;
  p["min_duration"] = s.min_duration;
  p["zone_radius"] = s.zone_radius;
  p["prop_radius"] = s.prop_radius;
  Json radii = Json::object();
  for (const auto& [name, r] : s.zone_radii) {
    radii[name] = r;
  }
  p["zone_radii"] = radii;
  p["keep_implied"] = s.keep_implied;
  p["both_directions"] = s.both_directions;
  p["split_at_gaps"] = s.split_at_gaps;
  p["references"] = s.references.empty() ? Json::array({"world", "props"}) : Json(s.references);
  p["objects"] = s.objects.empty() ? Json::array({"all"}) : Json(s.objects);
  p["units"] = {{"speed_tolerance", "m/s"}, {"drift_tolerance", "m"}, {"creep_speed", "m/s"},
                {"min_duration", "s"},      {"zone_radius", "m"},     {"prop_radius", "m"},
                {"zone_radii", "m"}};
  return p;
}

}  // namespace

void write_detection_json(std::ostream& out, const Take& take, const DetectionSettings& settings,
                          const std::vector<Constraint>& constraints,
                          const DetectionCounts& counts) {
  Json j;
  j["schema"] = "stillpoint/1";
  Json t;
  put_take_frames(t, take);
  put_take_unit(t, take);
  if (!take.clip.empty()) {
    t["clip"] = take.clip;  // as asked for, so that the take can be read again
  }
  if (!take.clips.empty()) {
    t["clips"] = clips_json(take);
  }
  if (!take.sparse_keys.empty()) {
    t["sparse_keys"] = sparse_keys_json(take);
  }
  j["take"] = std::move(t);
  j["parameters"] = parameters(settings);
  Json list = Json::array();
  std::map<std::string, std::size_t> by_kind{{"rigid", 0}, {"line", 0}, {"point", 0}};
  for (const Constraint& c : constraints) {
    Json e;
    e["object"] = take.objects[c.object].name;
    e["reference"] = reference_name(take, c.reference);
    e["kind"] = std::string(kind_name(c.kind));
    e["start"] = c.start;
    e["end"] = c.end;
    e["start_time"] = static_cast<double>(c.start) / take.fps;
    e["end_time"] = static_cast<double>(c.end) / take.fps;
    e["duration"] = static_cast<double>(c.end - c.start) / take.fps;
    e["point"] = vec(c.point);
    if (c.kind == ConstraintKind::line) {
      e["direction"] = vec(c.direction);
    }
    e["local_point"] = vec(c.local_point);
    if (c.kind == ConstraintKind::line) {
      e["local_direction"] = vec(c.local_direction);
    }
    e["max_drift"] = c.max_drift;
    // Frames of the constraint on which the object's or the reference's pose was
    // interpolated, not measured (C3D gaps): only when there are any.
    const std::size_t interpolated = interpolated_frames(take, c);
    if (interpolated > 0) {
      e["interpolated_frames"] = interpolated;
    }
    list.push_back(std::move(e));
    ++by_kind[std::string(kind_name(c.kind))];
  }
  j["constraints"] = std::move(list);
  j["summary"] = {{"pairs", counts.pairs},
                  {"elementary", counts.elementary},
                  {"constraints", constraints.size()},
                  {"by_kind", by_kind},
                  {"implied_through_world", counts.implied_through_world},
                  {"implied_along_skeleton", counts.implied_along_skeleton}};
  const ReportSummary summary = summarize(take, constraints, counts.prop_examined_with_holder);
  if (!summary.feet.empty()) {
    nlohmann::ordered_json feet = nlohmann::ordered_json::array();
    for (const FootSummary& f : summary.feet) {
      nlohmann::ordered_json prints = nlohmann::ordered_json::array();
      for (const auto& [first, last] : f.prints) {
        prints.push_back({first, last});
      }
      feet.push_back({{"foot", f.foot},
                      {"footprints", f.footprints()},
                      {"frames", f.frames()},
                      {"prints", std::move(prints)}});
    }
    j["summary"]["feet"] = std::move(feet);
  }
  const std::vector<LabelledEventMatch> matches =
      match_labelled_events(take, gait_events(summary.feet, take.frames));
  if (!matches.empty()) {
    nlohmann::ordered_json labelled = nlohmann::ordered_json::array();
    for (const LabelledEventMatch& m : matches) {
      const LabelledEvent& e = take.labelled_events[m.labelled];
      nlohmann::ordered_json entry{{"context", e.context},   {"label", e.label},
                                   {"time", e.time},         {"frame", *e.frame},
                                   {"found_frame", nullptr}, {"error_frames", nullptr}};
      if (m.found) {
        entry["found_frame"] = *m.found;
        entry["error_frames"] = static_cast<long long>(*m.found) - static_cast<long long>(*e.frame);
      }
      labelled.push_back(std::move(entry));
    }
    j["summary"]["labelled_events"] = std::move(labelled);
  }
  if (!take.force_plates.empty()) {
    nlohmann::ordered_json plates = nlohmann::ordered_json::array();
    for (const PlateContactMatch& m : match_plate_contacts(take, summary.feet)) {
      const ForcePlate& plate = take.force_plates[m.plate];
      nlohmann::ordered_json entry{{"file", take.files.at(plate.file)},
                                   {"number", plate.number},
                                   {"threshold", kPlateContactNewtons},
                                   {"loaded", {m.loaded.first, m.loaded.second}},
                                   {"foot", nullptr},
                                   {"footprint", nullptr},
                                   {"onset_error_frames", nullptr},
                                   {"offset_error_frames", nullptr}};
      if (m.foot) {
        entry["foot"] = summary.feet[*m.foot].foot;
        entry["footprint"] = {m.print.first, m.print.second};
        entry["onset_error_frames"] = m.onset_error();
        entry["offset_error_frames"] = m.offset_error();
      }
      plates.push_back(std::move(entry));
    }
    j["summary"]["force_plates"] = std::move(plates);
  }
  if (summary.gaps.objects > 0) {
    j["summary"]["gaps"] = {{"objects", summary.gaps.objects},
                            {"most_frames", summary.gaps.most_frames},
                            {"constraints", summary.gaps.constraints}};
  }
  if (!summary.props.empty()) {
    nlohmann::ordered_json props = nlohmann::ordered_json::array();
    for (const PropSummary& p : summary.props) {
      nlohmann::ordered_json e{{"prop", p.prop}, {"moving_frames", p.moving_frames}};
      if (p.held_examined) {
        e["held_frames"] = p.held_frames;
      }
      props.push_back(std::move(e));
    }
    j["summary"]["props"] = std::move(props);
  }
  if (!counts.raised_speed_tolerances.empty()) {
    nlohmann::ordered_json raised = nlohmann::ordered_json::array();
    for (const RaisedSpeedTolerance& r : counts.raised_speed_tolerances) {
      raised.push_back({{"object", take.objects[r.object].name},
                        {"reference", reference_name(take, r.reference)},
                        {"speed_tolerance", r.speed}});
    }
    j["summary"]["raised_speed_tolerances"] = std::move(raised);
  }
  out << json_text(j) << '\n';
}

std::vector<std::pair<std::size_t, const char*>> implied_counts(const DetectionCounts& counts) {
  std::vector<std::pair<std::size_t, const char*>> out;
  if (counts.implied_through_world > 0) {
    out.emplace_back(counts.implied_through_world,
                     "more between objects, both still against the world");
  }
  if (counts.implied_along_skeleton > 0) {
    out.emplace_back(counts.implied_along_skeleton,
                     "more between segments, through a segment between them");
  }
  return out;
}

std::string raised_tolerances_text(const Take& take, const DetectionCounts& counts,
                                   std::size_t columns) {
  const std::vector<RaisedSpeedTolerance>& raised = counts.raised_speed_tolerances;
  if (raised.empty()) {
    return {};
  }
  const auto most =
      std::max_element(raised.begin(), raised.end(),
                       [](const RaisedSpeedTolerance& a, const RaisedSpeedTolerance& b) {
                         return a.speed < b.speed;
                       });
  char head[160];
  std::snprintf(head, sizeof head, "raised the speed tolerance of %zu of %zu pairs, up to %.3g m/s",
                raised.size(), counts.pairs, most->speed);
  const std::string pair = " (" + take.objects[most->object].name + " against " +
                           reference_name(take, most->reference) + ")";
  std::string text = head;
  if (text.size() + pair.size() <= columns) {
    text += pair;
  }
  return text;
}

void write_detection_text(std::ostream& out, const Take& take, const DetectionSettings& settings,
                          const std::vector<Constraint>& constraints,
                          const DetectionCounts& counts) {
  char line[512];
  out << "stillpoint detect\n";
  for (std::size_t i = 0; i < take.files.size(); ++i) {
    out << (i ? "          " : "take      ") << take.files[i] << file_cut_note(take, i) << '\n';
  }
  for (std::size_t i = 0; i < take.skeleton_files.size(); ++i) {
    out << (i ? "          " : "skeleton  ") << take.skeleton_files[i] << '\n';
  }
  std::snprintf(line, sizeof line, "frames    %zu at %g fps (%.3f s", take.frames, take.fps,
                take.duration());
  out << line << frame_rate_clause(take) << ')';
  if (take.file_first_frame != 0) {
    out << ", numbered from " << take.file_first_frame << " in the file";
  }
  out << '\n';
  std::snprintf(line, sizeof line, "unit      %s, %g m per unit (%s)\n",
                std::string(unit_name(take.unit)).c_str(), take.metres_per_unit,
                take.unit_guessed ? "guessed, see --unit" : take.unit_reason.c_str());
  out << line;
  const std::vector<std::string> clips = clip_lines(take);
  for (std::size_t i = 0; i < clips.size(); ++i) {
    out << (i ? "          " : "clips     ") << clips[i] << '\n';
  }
  const std::vector<std::string> sparse = sparse_keys_lines(take);
  for (std::size_t i = 0; i < sparse.size(); ++i) {
    out << (i ? "          " : "keys      ") << sparse[i] << '\n';
  }
  std::snprintf(line, sizeof line,
                "settings  speed tolerance %g m/s, drift tolerance %g m, min duration %g s,\n"
                "          zone radius %g m, prop radius %g m, noise adaptation %s\n",
                settings.speed_tolerance, settings.drift_tolerance, settings.min_duration,
                settings.zone_radius, settings.prop_radius, settings.adapt_to_noise ? "on" : "off");
  out << line;
  std::string refs = "world and props";
  if (!settings.references.empty()) {
    refs.clear();
    for (const std::string& r : settings.references) {
      refs += (refs.empty() ? "" : ",") + r;
    }
  }
  // The objects by name while the line stays within 100 columns, else how many of the take's.
  const std::string head = "          references " + refs + ", objects ";
  const std::string tail = settings.keep_implied ? ", implied constraints kept" : "";
  std::string objects = settings.objects.empty() ? std::string("all") : std::string();
  for (const std::string& o : settings.objects) {
    objects += (objects.empty() ? "" : ",") + o;
  }
  if (head.size() + objects.size() + tail.size() > 100) {
    objects =
        std::to_string(settings.objects.size()) + " of " + std::to_string(take.objects.size());
  }
  out << head << objects << tail << "\n";
  for (const auto& [name, r] : settings.zone_radii) {
    out << "          zone radius of " << name << ": " << r << " m\n";
  }
  if (settings.both_directions) {
    out << "          swept forward and backward in time\n";
  }
  if (settings.split_at_gaps) {
    out << "          split at gaps: constraints on measured frames only\n";
  }

  // Constraints grouped by reference, then object, in report order.
  std::string group;
  std::string row;
  std::string direction;
  for (const Constraint& c : constraints) {
    const std::string g =
        take.objects[c.object].name + " against " + reference_name(take, c.reference);
    if (g != group) {
      group = g;
      std::size_t n = 0;
      for (const Constraint& k : constraints) {
        n += k.object == c.object && k.reference == c.reference;
      }
      out << "\n" << g << " (" << n << ")\n";
      out << "  kind      frames        seconds          point                        "
             "direction           drift\n";
    }
    // "  %-5s %6zu-%-6zu %7.3f-%-7.3f %8.3f %8.3f %8.3f   %-17s %8.4g\n", with the
    // direction "%5.2f %5.2f %5.2f" for lines (io/text_format.hpp).
    constexpr auto fixed = std::chars_format::fixed;
    row.assign("  ");
    append_padded(row, kind_name(c.kind), 5, Align::left);
    row += ' ';
    append_size(row, c.start, 6);
    row += '-';
    append_size(row, c.end, 6, Align::left);
    row += ' ';
    append_double(row, static_cast<double>(c.start) / take.fps, fixed, 3, 7);
    row += '-';
    append_double(row, static_cast<double>(c.end) / take.fps, fixed, 3, 7, Align::left);
    for (int k = 0; k < 3; ++k) {
      row += ' ';
      append_double(row, c.point[k], fixed, 3, 8);
    }
    row += "   ";
    direction.clear();
    if (c.kind == ConstraintKind::line) {
      for (int k = 0; k < 3; ++k) {
        if (k > 0) {
          direction += ' ';
        }
        append_double(direction, c.direction[k], fixed, 2, 5);
      }
    }
    append_padded(row, direction, 17, Align::left);
    row += ' ';
    append_double(row, c.max_drift, std::chars_format::general, 4, 8);
    if (const std::size_t n = interpolated_frames(take, c); n > 0) {
      row += "  (";
      append_size(row, n, 0);
      row += " interpolated)";
    }
    row += '\n';
    out << row;
  }

  const ReportSummary s = summarize(take, constraints, counts.prop_examined_with_holder);
  std::snprintf(line, sizeof line,
                "\nsummary   %zu constraints: %zu rigid, %zu line, %zu point; %zu pairs, %zu "
                "elementary\n",
                constraints.size(), s.rigid, s.line, s.point, counts.pairs, counts.elementary);
  out << line;
  for (const auto& [count, what] : implied_counts(counts)) {
    out << "implied   " << count << ' ' << what << " (not listed)\n";
  }
  if (const std::string raised = raised_tolerances_text(take, counts, 90); !raised.empty()) {
    out << "jitter    " << raised << '\n';
  }
  const std::vector<std::string> gaps = describe_gaps(take, s.gaps, settings.split_at_gaps);
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    out << (k == 0 ? "gaps      " : "          ") << gaps[k] << '\n';
  }
  for (const FootSummary& f : s.feet) {
    std::snprintf(line, sizeof line, "footprints %-24s %3zu (%zu frames, %.1f %% of the take)\n",
                  f.foot.c_str(), f.footprints(), f.frames(),
                  100.0 * static_cast<double>(f.frames()) / static_cast<double>(take.frames));
    out << line;
  }
  const std::vector<LabelledEventMatch> matches =
      match_labelled_events(take, gait_events(s.feet, take.frames));
  if (!matches.empty()) {
    out << "labelled   " << describe_matches(take, matches) << '\n';
  }
  const std::vector<PlateContactMatch> loadings = match_plate_contacts(take, s.feet);
  const std::vector<std::string> plate_lines = describe_plate_matches(take, s.feet, loadings);
  for (std::size_t k = 0; k < plate_lines.size(); ++k) {
    out << (k == 0 ? "plates     " : "           ") << plate_lines[k] << '\n';
  }
  for (const PropSummary& p : s.props) {
    if (p.held_examined) {
      std::snprintf(line, sizeof line,
                    "prop       %-24s moves on %zu frames, %zu of them (%.1f %%) with a "
                    "constraint against another object\n",
                    p.prop.c_str(), p.moving_frames, p.held_frames,
                    p.moving_frames == 0 ? 0.0
                                         : 100.0 * static_cast<double>(p.held_frames) /
                                               static_cast<double>(p.moving_frames));
    } else {
      std::snprintf(line, sizeof line,
                    "prop       %-24s moves on %zu frames (not examined against other objects)\n",
                    p.prop.c_str(), p.moving_frames);
    }
    out << line;
  }
  out << "geometry in file units; point and direction in the reference's coordinates\n";
}

}  // namespace stillpoint
