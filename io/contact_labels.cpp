#include "io/contact_labels.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/csv_field.hpp"
#include "io/input_error.hpp"
#include "io/report_summary.hpp"
#include "kernel/ascii.hpp"
#include "kernel/order_statistics.hpp"

namespace stillpoint {
namespace {

// The fields of a CSV line, trailing spaces and a carriage return dropped; a field that
// starts with a double quote runs to the closing one ("" inside is a quote).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;  // inside a quoted field
  const auto finish = [&] {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) {
      cell.pop_back();
    }
    out.push_back(std::move(cell));
    cell.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else if (c == ',') {
      finish();
    } else {
      cell += c;
    }
  }
  finish();
  return out;
}

// Per frame of `frames`, whether one of `intervals` ([start, end], inclusive, within the
// frames) covers it. Sorted first, so that overlapping intervals cost their union.
std::vector<bool> covered(std::size_t frames,
                          std::vector<std::pair<std::size_t, std::size_t>> intervals) {
  std::sort(intervals.begin(), intervals.end());
  std::vector<bool> contact(frames, false);
  std::size_t marked = 0;  // frames before this are marked where they should be
  for (const auto& [s, e] : intervals) {
    if (e + 1 > marked) {
      const std::size_t from = std::max(s, marked);
      std::fill(contact.begin() + static_cast<std::ptrdiff_t>(from),
                contact.begin() + static_cast<std::ptrdiff_t>(e + 1), true);
      marked = e + 1;
    }
  }
  return contact;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, "cannot open");
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double's range.
    throw InputError(path, 0, std::string("invalid JSON (") + e.what() + "), expected a report");
  }
}

void require_report(const nlohmann::json& j, const std::string& path) {
  // Tested by kind before any value is read: a field of another type is no report either.
  const auto schema = j.is_object() ? j.find("schema") : j.end();
  if (!j.is_object() || schema == j.end() || *schema != "stillpoint/1" || !j.contains("take") ||
      !j["take"].is_object() || !j["take"].contains("frames") || !j.contains("constraints") ||
      !j["constraints"].is_array()) {
    throw InputError(path, 0, "expected a stillpoint report (\"schema\": \"stillpoint/1\")");
  }
}

// A count or a frame number of a report: a JSON integer from 0 to 2^53 (a float, a negative
// or a larger number is no frame: converting it would be undefined).
std::size_t whole_number(const nlohmann::json& v, const std::string& path, const char* what) {
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > (std::uint64_t{1} << 53)) {
    throw InputError(
        path, 0,
        std::string("expected a whole number for ") + what + ", found " + v.dump().substr(0, 32));
  }
  return static_cast<std::size_t>(v.get<std::uint64_t>());
}

// The most contact labels a report gives, names times frames (128 MiB as bits): a report's
// frame count is a claim its size does not bound, so it is checked before the labels are
// allocated (the intervals before them are as many as the report's constraints). A 31-segment
// skeleton may have 34 million frames, 80 hours at 120 fps.
constexpr std::size_t kMaxNameFrames = std::size_t{1} << 30;

}  // namespace

ContactLabels read_contact_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, "cannot open");
  }
  ContactLabels labels;
  std::string line;
  if (!std::getline(in, line)) {
    throw InputError(path, 0, "empty file, expected a header frame,NAME1,NAME2,...");
  }
  if (line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line.erase(0, 3);  // UTF-8 byte order mark
  }
  std::vector<std::string> header = split(line);
  for (std::string& h : header) {
    while (!h.empty() && h.front() == ' ') {
      h.erase(0, 1);
    }
  }
  if (header.size() < 2 || ascii_lower(header[0]) != "frame") {
    throw InputError(path, 1, "expected a header frame,NAME1,NAME2,...");
  }
  labels.names.assign(header.begin() + 1, header.end());
  labels.contact.assign(labels.names.size(), {});
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") {
      continue;
    }
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      throw InputError(path, line_no,
                       "expected " + std::to_string(header.size()) + " values, found " +
                           std::to_string(cells.size()));
    }
    std::size_t frame = 0;
    const auto [p, ec] = std::from_chars(cells[0].data(), cells[0].data() + cells[0].size(), frame);
    if (ec != std::errc() || p != cells[0].data() + cells[0].size() || frame != labels.frames) {
      throw InputError(path, line_no,
                       "expected frame " + std::to_string(labels.frames) + ", found '" +
                           cells[0].substr(0, 32) + "'");
    }
    for (std::size_t k = 1; k < cells.size(); ++k) {
      if (cells[k] != "0" && cells[k] != "1") {
        throw InputError(path, line_no,
                         "expected 0 or 1 for " + labels.names[k - 1] + ", found '" +
                             cells[k].substr(0, 32) + "'");
      }
      labels.contact[k - 1].push_back(cells[k] == "1");
    }
    ++labels.frames;
  }
  if (labels.frames == 0) {
    throw InputError(path, line_no, "no frames after the header");
  }
  return labels;
}

ContactLabels read_report_contacts(const std::string& path) {
  const nlohmann::json j = read_json(path);
  require_report(j, path);
  ContactLabels labels;
  try {
    labels.frames = whole_number(j["take"]["frames"], path, "take.frames");
    labels.fps = j["take"].value("fps", 0.0);
    if (labels.frames == 0 || labels.frames > (std::size_t{1} << 31)) {
      throw InputError(path, 0, "expected a frame count from 1 to 2^31");
    }
    // Intervals by object, in the order objects first appear; merged before the frames are
    // marked, so that overlapping constraints cost their union (many constraints over a long
    // take would otherwise mark the same frames again and again).
    std::map<std::string, std::size_t> index;
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> intervals;
    for (const auto& c : j["constraints"]) {
      if (c.at("reference").get<std::string>() != "world") {
        continue;
      }
      const std::string name = c.at("object").get<std::string>();
      const std::size_t s = whole_number(c.at("start"), path, "a constraint's start");
      const std::size_t e = whole_number(c.at("end"), path, "a constraint's end");
      if (s > e || e >= labels.frames) {
        throw InputError(path, 0, "constraint of " + name + " outside the take's frames");
      }
      auto it = index.find(name);
      if (it == index.end()) {
        it = index.emplace(name, labels.names.size()).first;
        labels.names.push_back(name);
        intervals.emplace_back();
      }
      intervals[it->second].emplace_back(s, e);
    }
    if (labels.names.size() > kMaxNameFrames / labels.frames) {
      throw InputError(path, 0,
                       "expected at most 2^30 contact labels, found " +
                           std::to_string(labels.names.size()) + " objects with constraints over " +
                           std::to_string(labels.frames) + " frames");
    }
    for (auto& v : intervals) {
      labels.contact.push_back(covered(labels.frames, std::move(v)));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("malformed report: ") + e.what());
  }
  return labels;
}

ContactLabels world_contacts(const Take& take, const std::vector<Constraint>& constraints,
                             const std::vector<std::size_t>& objects) {
  ContactLabels labels;
  labels.frames = take.frames;
  labels.fps = take.fps;
  for (const std::size_t o : objects) {
    std::vector<std::pair<std::size_t, std::size_t>> intervals;
    for (const Constraint& c : constraints) {
      if (c.object == o && !c.reference) {
        intervals.emplace_back(c.start, c.end);
      }
    }
    labels.names.push_back(take.objects[o].name);
    labels.contact.push_back(covered(take.frames, std::move(intervals)));
  }
  return labels;
}

void write_contact_csv(std::ostream& out, const ContactLabels& labels) {
  std::string line = "frame";
  for (const std::string& name : labels.names) {
    line += ',' + csv_field(replace_control_characters(name));
  }
  out << line << '\n';
  for (std::size_t f = 0; f < labels.frames; ++f) {
    line = std::to_string(f);
    for (const std::vector<bool>& contact : labels.contact) {
      line += contact[f] ? ",1" : ",0";
    }
    out << line << '\n';
  }
}

ReportTake read_report_take(const std::string& path) {
  const nlohmann::json j = read_json(path);
  require_report(j, path);
  ReportTake t;
  try {
    t.files = j["take"].at("files").get<std::vector<std::string>>();
    t.unit = j["take"].value("unit", std::string());
    t.clip = j["take"].value("clip", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("malformed report: ") + e.what());
  }
  return t;
}

std::vector<std::string> heuristic_names() {
  return {"lafan1", "humanml3d", "humor"};
}

namespace {

// Speed of object o's joint at frame f, m/s (backward difference; frame 0 takes frame 1's).
double joint_speed(const Take& take, const Object& o, std::size_t f) {
  const std::size_t a = f == 0 ? 0 : f - 1;
  const std::size_t b = f == 0 ? std::min<std::size_t>(1, take.frames - 1) : f;
  return (o.world[b].translation - o.world[a].translation).norm() * take.metres_per_unit * take.fps;
}

bool has(const std::string& name, const char* word) {
  return ascii_lower(name).find(word) != std::string::npos;
}

}  // namespace

ContactLabels heuristic_contacts(const Take& take, const std::string& heuristic) {
  ContactLabels labels;
  labels.frames = take.frames;
  labels.fps = take.fps;
  if (heuristic == "lafan1" || heuristic == "humanml3d") {
    // Squared per-frame displacement below a threshold, in the dataset's unit and rate.
    const double threshold = heuristic == "lafan1" ? std::sqrt(0.02) * 0.01 * 30.0  // cm, 30 fps
                                                   : std::sqrt(0.002) * 20.0;       // m, 20 fps
    for (const Object& o : take.objects) {
      if (!is_foot_name(o.name)) {
        continue;
      }
      std::vector<bool> c(take.frames, false);
      for (std::size_t f = 0; f < take.frames; ++f) {
        c[f] = joint_speed(take, o, f) < threshold;
      }
      labels.names.push_back(o.name);
      labels.contact.push_back(std::move(c));
    }
    return labels;
  }
  if (heuristic != "humor") {
    throw std::invalid_argument("unknown heuristic '" + heuristic +
                                "'; expected lafan1, humanml3d or humor");
  }
  // HuMoR (process_amass_data.py): speed below 0.005 m per frame at 30 fps, and height above
  // the floor below 0.04 m for toes and 0.08 m for ankles; the floor is the lowest median
  // height of the toes while they are slow.
  constexpr double kSpeed = 0.005 * 30.0;
  const Eigen::Vector3d up = up_axis(take);
  const auto height = [&](const Object& o, std::size_t f) {
    return up.dot(o.world[f].translation) * take.metres_per_unit;
  };
  double floor = INFINITY;
  for (const Object& o : take.objects) {
    if (!has(o.name, "toe")) {
      continue;
    }
    std::vector<double> h;
    for (std::size_t f = 0; f < take.frames; ++f) {
      if (joint_speed(take, o, f) < kSpeed) {
        h.push_back(height(o, f));
      }
    }
    if (!h.empty()) {
      floor = std::min(floor, nth_smallest(h, h.size() / 2));
    }
  }
  if (!std::isfinite(floor)) {
    floor = 0.0;
  }
  for (const Object& o : take.objects) {
    if (!is_foot_name(o.name)) {
      continue;
    }
    const double limit = has(o.name, "toe") ? 0.04 : 0.08;
    std::vector<bool> c(take.frames, false);
    for (std::size_t f = 0; f < take.frames; ++f) {
      c[f] = joint_speed(take, o, f) < kSpeed && height(o, f) - floor < limit;
    }
    labels.names.push_back(o.name);
    labels.contact.push_back(std::move(c));
  }
  return labels;
}

}  // namespace stillpoint
