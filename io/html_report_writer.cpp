#include "io/html_report_writer.hpp"
#include "io/clip_listing.hpp"
#include "io/file_cut_note.hpp"
#include "io/frame_rate_note.hpp"
#include "io/labelled_event_match.hpp"
#include "io/plate_contact_match.hpp"
#include "io/sparse_keys_note.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>

#include "io/report_summary.hpp"

namespace stillpoint {
namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string num(double v, int digits = 4) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

const char* colour(ConstraintKind k) {
  switch (k) {
    case ConstraintKind::rigid:
      return "#2b6cb0";
    case ConstraintKind::line:
      return "#dd6b20";
    case ConstraintKind::point:
      return "#38a169";
  }
  return "#000";
}

std::string interpolated_note(const Take& take, const Constraint& c) {
  const std::size_t n = interpolated_frames(take, c);
  return n > 0 ? ", " + std::to_string(n) + " frames interpolated" : std::string();
}

std::string details(const Take& take, const Constraint& c) {
  return take.objects[c.object].name + " / " + reference_name(take, c.reference) + ": " +
         std::string(kind_name(c.kind)) + ", frames " + std::to_string(c.start) + "-" +
         std::to_string(c.end) + " (" + num(c.start / take.fps) + "-" + num(c.end / take.fps) +
         " s), point (" + num(c.point.x()) + ", " + num(c.point.y()) + ", " + num(c.point.z()) +
         "), drift " + num(c.max_drift) + interpolated_note(take, c);
}

void timeline(std::ostream& out, const Take& take, const std::vector<Constraint>& cs) {
  // One row per (object, reference) pair that has constraints, in report order.
  std::vector<std::pair<std::size_t, std::optional<std::size_t>>> rows;
  for (const Constraint& c : cs) {
    const auto key = std::make_pair(c.object, c.reference);
    if (std::find(rows.begin(), rows.end(), key) == rows.end()) {
      rows.push_back(key);
    }
  }
  // The labels' column fits the longest label (11 px text, at most 7 px a character), from
  // 260 to 480 px; a longer label shows its end, after an ellipsis, and all of it on hover.
  constexpr std::size_t kLabelChars = 68;
  constexpr double kCharWidth = 7.0;
  const auto row_name = [&](std::size_t r) {
    return take.objects[rows[r].first].name + " / " + reference_name(take, rows[r].second);
  };
  std::size_t longest = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    longest = std::max(longest, std::min(row_name(r).size(), kLabelChars));
  }
  const double label = std::max(260.0, 12.0 + kCharWidth * static_cast<double>(longest));
  const double plot = 730, width = label + plot + 10, row_h = 16;
  const double h = row_h * static_cast<double>(rows.size()) + 30;
  const double x_per_frame = plot / static_cast<double>(std::max<std::size_t>(1, take.frames - 1));
  out << "<svg id=\"timeline\" width=\"" << width << "\" height=\"" << h << "\" viewBox=\"0 0 "
      << width << ' ' << h << "\">\n";
  // Time axis, one tick per second.
  for (double t = 0; t <= take.duration() + 1e-9; t += 1.0) {
    const double x = label + t * take.fps * x_per_frame;
    out << "<line x1=\"" << num(x, 6) << "\" y1=\"0\" x2=\"" << num(x, 6) << "\" y2=\"" << h - 20
        << "\" class=\"grid\"/><text x=\"" << num(x, 6) << "\" y=\"" << h - 6
        << "\" class=\"tick\">" << num(t) << " s</text>\n";
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = static_cast<double>(r) * row_h;
    const std::string name = row_name(r);
    out << "<text x=\"" << label - 6 << "\" y=\"" << y + 12 << "\" class=\"row\">";
    if (name.size() > kLabelChars) {
      // The end of the name, from a character's first byte (UTF-8).
      std::size_t from = name.size() - (kLabelChars - 1);
      while (from < name.size() && (static_cast<unsigned char>(name[from]) & 0xC0) == 0x80) {
        ++from;
      }
      out << "<title>" << escape(name) << "</title>\u2026" << escape(name.substr(from));
    } else {
      out << escape(name);
    }
    out << "</text>\n";
    // The frames filled in for the row's object or reference (C3D gaps), under its
    // constraints: where --split-at-gaps ends them, and where the others count them.
    const auto filled = [&](std::size_t f) {
      return filled_at(take, rows[r].first, rows[r].second, f);
    };
    for (std::size_t f = 0; f < take.frames; ++f) {
      if (!filled(f)) {
        continue;
      }
      std::size_t last = f;
      while (last + 1 < take.frames && filled(last + 1)) {
        ++last;
      }
      out << "<rect class=\"gap\" x=\"" << num(label + static_cast<double>(f) * x_per_frame, 6)
          << "\" y=\"" << y << "\" width=\""
          << num(std::max(1.0, static_cast<double>(last - f) * x_per_frame), 6) << "\" height=\""
          << row_h << "\"><title>"
          << (f == last ? "frame " + std::to_string(f)
                        : "frames " + std::to_string(f) + '-' + std::to_string(last))
          << " filled in, not measured</title></rect>\n";
      f = last;
    }
    for (const Constraint& c : cs) {
      if (c.object != rows[r].first || c.reference != rows[r].second) {
        continue;
      }
      const double x0 = label + static_cast<double>(c.start) * x_per_frame;
      const double w = std::max(1.0, static_cast<double>(c.end - c.start) * x_per_frame);
      const double dy = c.kind == ConstraintKind::rigid  ? 1
                        : c.kind == ConstraintKind::line ? 5
                                                         : 9;
      out << "<rect class=\"c " << kind_name(c.kind) << "\" x=\"" << num(x0, 6) << "\" y=\""
          << y + dy << "\" width=\"" << num(w, 6) << "\" height=\"" << row_h - 2 - dy + 1
          << "\" fill=\"" << colour(c.kind) << "\"><title>" << escape(details(take, c))
          << "</title></rect>\n";
    }
  }
  out << "</svg>\n";
}

void top_view(std::ostream& out, const Take& take, const std::vector<Constraint>& cs) {
  std::vector<const Constraint*> world;
  for (const Constraint& c : cs) {
    if (!c.reference) {
      world.push_back(&c);
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const Constraint* c : world) {
    lo = lo.cwiseMin(c->point);
    hi = hi.cwiseMax(c->point);
  }
  int up = 1;
  up_axis(take).cwiseAbs().maxCoeff(&up);
  // The ground axes, the longer one across the page, at one scale (lengths are true).
  int a = up == 0 ? 1 : 0;
  int b = up == 2 ? 1 : 2;
  if (!world.empty() && hi[b] - lo[b] > hi[a] - lo[a]) {
    std::swap(a, b);
  }
  const double size = 960, pad = 20;
  const double ra = std::max(1e-9, hi[a] - lo[a]), rb = std::max(1e-9, hi[b] - lo[b]);
  const double scale = world.empty() ? 1.0 : (size - 2 * pad) / ra;
  const double height = std::max(120.0, rb * scale + 2 * pad);
  const auto px = [&](const Eigen::Vector3d& p) {
    return std::make_pair(pad + (p[a] - lo[a]) * scale, height - pad - (p[b] - lo[b]) * scale);
  };
  // Lines are drawn 0.1 m either side of their point, or a fortieth of the scene's width when
  // that is less (the hinges of a hand's fingers over a table top).
  const double half_line = std::min(0.1 / take.metres_per_unit, std::max(ra, rb) / 40.0);
  out << "<svg id=\"topview\" width=\"" << size << "\" height=\"" << num(height, 6)
      << "\" viewBox=\"0 0 " << size << ' ' << num(height, 6) << "\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << size << "\" height=\"" << num(height, 6)
      << "\" class=\"ground\"/>\n";
  for (const Constraint* c : world) {
    const auto [x, y] = px(c->point);
    const bool foot = is_foot_name(take.objects[c->object].name);
    out << "<g class=\"w " << kind_name(c->kind) << (foot ? " foot" : "") << "\"><title>"
        << escape(details(take, *c)) << "</title>";
    if (c->kind == ConstraintKind::line) {
      const Eigen::Vector3d d = c->direction * half_line;
      const auto [x0, y0] = px(c->point - d);
      const auto [x1, y1] = px(c->point + d);
      out << "<line x1=\"" << num(x0, 6) << "\" y1=\"" << num(y0, 6) << "\" x2=\"" << num(x1, 6)
          << "\" y2=\"" << num(y1, 6) << "\" stroke=\"" << colour(c->kind) << "\"/>";
    } else {
      out << "<circle cx=\"" << num(x, 6) << "\" cy=\"" << num(y, 6) << "\" r=\""
          << (c->kind == ConstraintKind::rigid ? 5 : 3) << "\" fill=\"" << colour(c->kind)
          << "\"/>";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
}

// Per foot: its height above its lowest point and its speed over the take, with the frames
// its world constraints cover shaded: footprints should sit where the foot is low and slow;
// a force plate's loadings (match_plate_contacts of s.feet) matched to one of its footprints
// as a strip along the top.
void foot_charts(std::ostream& out, const Take& take, const std::vector<Constraint>& cs,
                 const ReportSummary& s, const std::vector<PlateContactMatch>& loadings) {
  const Eigen::Vector3d up = up_axis(take);
  const double width = 960, height = 110, label = 10;
  const double x_per_frame =
      (width - 2 * label) / static_cast<double>(std::max<std::size_t>(1, take.frames - 1));
  for (const FootSummary& foot : s.feet) {
    const Object& o = take.objects[foot.object];
    std::vector<double> h(take.frames), v(take.frames, 0.0);
    for (std::size_t f = 0; f < take.frames; ++f) {
      h[f] = up.dot(o.world[f].translation) * take.metres_per_unit;
      if (f > 0) {
        v[f] = (o.world[f].translation - o.world[f - 1].translation).norm() * take.metres_per_unit *
               take.fps;
      }
    }
    v[0] = take.frames > 1 ? v[1] : 0.0;
    const double h0 = *std::min_element(h.begin(), h.end());
    const double hr = std::max(1e-6, *std::max_element(h.begin(), h.end()) - h0);
    out << "<h3>" << escape(foot.foot) << "</h3>\n<svg class=\"foot\" width=\"" << width
        << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
    for (const Constraint& c : cs) {
      if (!c.reference && std::binary_search(foot.parts.begin(), foot.parts.end(), c.object)) {
        out << "<rect class=\"band\" x=\"" << num(label + c.start * x_per_frame, 6)
            << "\" y=\"0\" width=\"" << num(std::max(1.0, (c.end - c.start) * x_per_frame), 6)
            << "\" height=\"" << height << "\"><title>" << escape(details(take, c))
            << "</title></rect>\n";
      }
    }
    const auto polyline = [&](const std::vector<double>& y, double lo, double range,
                              const char* cls) {
      out << "<polyline class=\"" << cls << "\" points=\"";
      for (std::size_t f = 0; f < take.frames; ++f) {
        const double t = std::clamp((y[f] - lo) / range, 0.0, 1.0);
        out << num(label + f * x_per_frame, 6) << ',' << num(height - 5 - t * (height - 10), 5)
            << ' ';
      }
      out << "\"/>\n";
    };
    for (const PlateContactMatch& m : loadings) {
      if (m.foot && &s.feet[*m.foot] == &foot) {
        out << "<rect class=\"plate\" x=\""
            << num(label + static_cast<double>(m.loaded.first) * x_per_frame, 6)
            << "\" y=\"0\" width=\""
            << num(std::max(1.0,
                            static_cast<double>(m.loaded.second - m.loaded.first) * x_per_frame),
                   6)
            << "\" height=\"5\"><title>" << escape(describe_plate_match(take, s.feet, m))
            << "</title></rect>\n";
      }
    }
    polyline(h, h0, hr, "height");
    polyline(v, 0.0, 2.0, "speed");
    // The file's labelled strikes and offs of this foot's side (a C3D file's EVENT group).
    const char side = name_side(foot.foot);
    for (const LabelledEvent& e : take.labelled_events) {
      const std::optional<bool> strike = labelled_strike(e);
      if (side == 0 || !e.frame || !strike || labelled_side(e) != side) {
        continue;
      }
      const double x = label + static_cast<double>(*e.frame) * x_per_frame;
      out << "<line class=\"" << (*strike ? "strike" : "off") << "\" x1=\"" << num(x, 6)
          << "\" x2=\"" << num(x, 6) << "\" y1=\"0\" y2=\"" << height << "\"><title>"
          << escape(e.context + " " + e.label + " (labelled in the file), frame " +
                    std::to_string(*e.frame))
          << "</title></line>\n";
    }
    out << "</svg>\n";
  }
}

}  // namespace

void write_html_report(std::ostream& out, const Take& take, const DetectionSettings& settings,
                       const std::vector<Constraint>& constraints, const DetectionCounts& counts) {
  const ReportSummary s = summarize(take, constraints, counts.prop_examined_with_holder);
  std::string title;
  for (const std::string& f : take.files) {
    title += (title.empty() ? "" : ", ") + f;
  }
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
      << "<title>stillpoint: " << escape(title) << "</title>\n<style>\n"
      << "body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#1a202c}"
         "h1{font-size:20px}h2{font-size:16px;margin-top:28px}"
         "table{border-collapse:collapse}td,th{padding:2px 10px;border-bottom:1px solid #e2e8f0;"
         "text-align:left}.grid{stroke:#edf2f7}.tick{font-size:10px;fill:#718096}"
         ".row{font-size:11px;text-anchor:end;fill:#2d3748}.ground{fill:#f7fafc;stroke:#cbd5e0}"
         ".w line{stroke-width:3}.foot circle{stroke:#1a202c;stroke-width:1}"
         ".key span{display:inline-block;width:12px;height:12px;margin:0 4px 0 14px}"
         "rect.c:hover,g.w:hover{opacity:.6}h3{font-size:13px;margin:10px 0 2px}"
         ".foot{background:#fff;border:1px solid #e2e8f0}.band{fill:#bee3f8}"
         "polyline{fill:none;stroke-width:1.5}.height{stroke:#2d3748}.speed{stroke:#e53e3e}"
         ".strike{stroke:#2f855a;stroke-width:2}.off{stroke:#805ad5;stroke-width:2;"
         "stroke-dasharray:4 3}"
         ".k-height{background:#2d3748}.k-speed{background:#e53e3e}.k-band{background:#bee3f8}"
         ".k-strike{background:#2f855a}.k-off{background:#805ad5}.plate{fill:#dd6b20}"
         ".k-plate{background:#dd6b20}.gap{fill:#cbd5e0}.k-gap{background:#cbd5e0}"
         "\n</style></head>\n<body>\n"
      << "<h1>stillpoint: " << escape(title) << "</h1>\n";
  out << "<h2>Take and settings</h2>\n<table id=\"settings\">\n"
      << "<tr><th>frames</th><td>" << take.frames << " at " << num(take.fps) << " fps ("
      << num(take.duration()) << " s" << escape(frame_rate_clause(take)) << ")</td></tr>\n"
      << "<tr><th>unit</th><td>" << unit_name(take.unit) << " (" << num(take.metres_per_unit)
      << " m per unit; " << (take.unit_guessed ? "guessed: " : "") << escape(take.unit_reason)
      << ")</td></tr>\n";
  for (std::size_t f = 0; f < take.files.size(); ++f) {
    const std::string note = file_cut_note(take, f);
    if (!note.empty()) {
      out << "<tr><th>cut</th><td>" << escape(take.files[f] + note) << "</td></tr>\n";
    }
  }
  for (const std::string& line : clip_lines(take)) {
    out << "<tr><th>clips</th><td>" << escape(line) << "</td></tr>\n";
  }
  for (const std::string& line : sparse_keys_lines(take)) {
    out << "<tr><th>keys</th><td>" << escape(line) << "</td></tr>\n";
  }
  out << "<tr><th>speed tolerance</th><td>" << num(settings.speed_tolerance) << " m/s"
      << (settings.adapt_to_noise ? ", raised where a pair's jitter is larger"
                                  : ", not adapted to noise")
      << "</td></tr>\n";
  if (const std::string raised =
          raised_tolerances_text(take, counts, std::numeric_limits<std::size_t>::max());
      !raised.empty()) {
    out << "<tr><th>jitter</th><td><details id=\"raised\"><summary>" << escape(raised)
        << "</summary>";
    for (const RaisedSpeedTolerance& r : counts.raised_speed_tolerances) {
      out << "<div>" << escape(take.objects[r.object].name) << " against "
          << escape(reference_name(take, r.reference)) << ": " << num(r.speed) << " m/s</div>";
    }
    out << "</details></td></tr>\n";
  }
  out << "<tr><th>drift tolerance</th><td>" << num(settings.drift_tolerance) << " m</td></tr>\n"
      << "<tr><th>min duration</th><td>" << num(settings.min_duration) << " s</td></tr>\n"
      << "<tr><th>zone radius</th><td>" << num(settings.zone_radius) << " m (props "
      << num(settings.prop_radius) << " m)</td></tr>\n";
  const auto joined = [](const std::vector<std::string>& names, const char* none) {
    std::string text = names.empty() ? std::string(none) : std::string();
    for (const std::string& n : names) {
      text += (text.empty() ? "" : ", ") + n;
    }
    return text;
  };
  out << "<tr><th>references</th><td>" << escape(joined(settings.references, "world and props"))
      << "</td></tr>\n"
      << "<tr><th>objects</th><td>" << escape(joined(settings.objects, "all")) << "</td></tr>\n";
  for (const auto& [name, r] : settings.zone_radii) {
    out << "<tr><th>zone radius of " << escape(name) << "</th><td>" << num(r) << " m</td></tr>\n";
  }
  out << (settings.keep_implied
              ? "<tr><th>implied</th><td>kept: constraints that follow from others are "
                "listed</td></tr>\n"
              : "")
      << (settings.both_directions
              ? "<tr><th>sweeps</th><td>forward and backward in time</td></tr>\n"
              : "")
      << (settings.split_at_gaps
              ? "<tr><th>gaps</th><td>split at: constraints on measured frames only</td></tr>\n"
              : "")
      << "</table>\n";
  out << "<h2>Summary</h2>\n<table id=\"summary\">\n<tr><th>constraints</th><td>"
      << constraints.size() << " (" << s.rigid << " rigid, " << s.line << " line, " << s.point
      << " point) over " << counts.pairs << " pairs</td></tr>\n";
  for (const auto& [count, what] : implied_counts(counts)) {
    out << "<tr><th>implied</th><td>" << count << ' ' << what << " (not listed)</td></tr>\n";
  }
  for (const FootSummary& f : s.feet) {
    out << "<tr><th>footprints " << escape(f.foot) << "</th><td>" << f.footprints() << " ("
        << f.frames() << " frames)</td></tr>\n";
  }
  const std::vector<LabelledEventMatch> matches =
      match_labelled_events(take, gait_events(s.feet, take.frames));
  if (!matches.empty()) {
    out << "<tr><th>labelled events</th><td>" << escape(describe_matches(take, matches))
        << "</td></tr>\n";
  }
  const std::vector<PlateContactMatch> loadings = match_plate_contacts(take, s.feet);
  if (!loadings.empty()) {
    out << "<tr><th>force plates</th><td id=\"plates\">";
    const std::vector<std::string> lines = describe_plate_matches(take, s.feet, loadings);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      out << (k == 0 ? "" : "<br>") << escape(lines[k]);
    }
    out << "</td></tr>\n";
  }
  if (const std::vector<std::string> gaps = describe_gaps(take, s.gaps, settings.split_at_gaps);
      !gaps.empty()) {
    out << "<tr><th>filled frames</th><td id=\"gaps\">" << escape(gaps[0]) << "; "
        << escape(gaps[1]) << "</td></tr>\n";
  }
  for (const PropSummary& p : s.props) {
    out << "<tr><th>prop " << escape(p.prop) << "</th><td>moves on " << p.moving_frames
        << " frames, ";
    if (p.held_examined) {
      out << p.held_frames << " of them with a constraint against another object";
    } else {
      out << "not examined against other objects";
    }
    out << "</td></tr>\n";
  }
  out << "</table>\n<h2>Timeline</h2>\n<p class=\"key\"><span style=\"background:"
      << colour(ConstraintKind::rigid)
      << "\"></span>rigid<span style=\"background:" << colour(ConstraintKind::line)
      << "\"></span>line<span style=\"background:" << colour(ConstraintKind::point)
      << "\"></span>point"
      << (s.gaps.objects > 0
              ? "<span class=\"k-gap\"></span>filled in, not measured (a marker not seen)"
              : "")
      << "</p>\n";
  timeline(out, take, constraints);
  out << "<h2>Top view of the world constraints</h2>\n";
  top_view(out, take, constraints);
  if (!s.feet.empty()) {
    out << "<h2>Feet</h2>\n<p class=\"key\"><span class=\"k-height\"></span>height above "
           "its lowest<span class=\"k-speed\"></span>speed, 0 to 2 m/s<span "
           "class=\"k-band\"></span>covered by a constraint against the world";
    if (!take.labelled_events.empty()) {
      out << "<span class=\"k-strike\"></span>foot strike and <span class=\"k-off\"></span>foot "
             "off labelled in the file";
    }
    if (!take.force_plates.empty()) {
      out << "<span class=\"k-plate\"></span>a force plate loaded over "
          << num(kPlateContactNewtons) << " N";
    }
    out << "</p>\n";
    foot_charts(out, take, constraints, s, loadings);
  }
  // Records how many elements have a visible box: lets a headless browser test tell a
  // rendered page from a blank one.
  out << "<script>document.body.dataset.rendered=[...document.querySelectorAll('rect.c,g.w,"
         "table')].filter(e=>{const r=e.getBoundingClientRect();return r.width>0&&r.height>0})"
         ".length;</script>\n</body></html>\n";
}

}  // namespace stillpoint
