#include "io/contact_comparison.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "io/json_text.hpp"

namespace stillpoint {
namespace {

struct Run {
  std::size_t start, end;  // inclusive
};

std::vector<Run> runs(const std::vector<bool>& c) {
  std::vector<Run> out;
  for (std::size_t f = 0; f < c.size(); ++f) {
    if (c[f] && (f == 0 || !c[f - 1])) {
      out.push_back({f, f});
    }
    if (c[f]) {
      out.back().end = f;
    }
  }
  return out;
}

double ratio(std::size_t a, std::size_t b) {
  return b == 0 ? 1.0 : static_cast<double>(a) / static_cast<double>(b);
}

nlohmann::ordered_json error_json(const SignedError& e, double scale) {
  return {{"mean", e.mean * scale}, {"max_abs", e.max_abs * scale}};
}

}  // namespace

Comparison compare_contacts(const ContactLabels& reference, const ContactLabels& labels) {
  assert(reference.frames == labels.frames);
  Comparison out;
  out.fps = reference.fps;
  for (std::size_t k = 0; k < labels.names.size(); ++k) {
    const auto it = std::find(reference.names.begin(), reference.names.end(), labels.names[k]);
    if (it == reference.names.end()) {
      out.unmatched.push_back(labels.names[k]);
      continue;
    }
    const std::vector<bool>& ref =
        reference.contact[static_cast<std::size_t>(it - reference.names.begin())];
    const std::vector<bool>& lab = labels.contact[k];
    NameComparison n;
    n.name = labels.names[k];
    n.frames = labels.frames;
    for (std::size_t f = 0; f < labels.frames; ++f) {
      n.true_positive += ref[f] && lab[f];
      n.false_positive += !ref[f] && lab[f];
      n.false_negative += ref[f] && !lab[f];
    }
    n.precision = ratio(n.true_positive, n.true_positive + n.false_positive);
    n.recall = ratio(n.true_positive, n.true_positive + n.false_negative);
    n.f1 = n.precision + n.recall > 0 ? 2 * n.precision * n.recall / (n.precision + n.recall) : 0;
    const std::vector<Run> r = runs(ref);
    const std::vector<Run> l = runs(lab);
    n.reference_intervals = r.size();
    n.label_intervals = l.size();
    std::vector<bool> used(r.size(), false);
    double on_sum = 0, off_sum = 0;
    for (const Run& x : l) {
      std::size_t best = r.size(), best_overlap = 0;
      for (std::size_t i = 0; i < r.size(); ++i) {
        const std::size_t lo = std::max(x.start, r[i].start), hi = std::min(x.end, r[i].end);
        if (!used[i] && lo <= hi && hi - lo + 1 > best_overlap) {
          best_overlap = hi - lo + 1;
          best = i;
        }
      }
      if (best == r.size()) {
        continue;
      }
      used[best] = true;
      ++n.matched_intervals;
      const double on = static_cast<double>(x.start) - static_cast<double>(r[best].start);
      const double off = static_cast<double>(x.end) - static_cast<double>(r[best].end);
      on_sum += on;
      off_sum += off;
      n.onset.max_abs = std::max(n.onset.max_abs, std::abs(on));
      n.offset.max_abs = std::max(n.offset.max_abs, std::abs(off));
    }
    if (n.matched_intervals > 0) {
      n.onset.mean = on_sum / static_cast<double>(n.matched_intervals);
      n.offset.mean = off_sum / static_cast<double>(n.matched_intervals);
    }
    out.names.push_back(n);
  }
  return out;
}

void write_comparison_text(std::ostream& out, const Comparison& c) {
  char line[256];
  out << "name                       precision recall   f1     intervals     onset (frames) "
         "offset (frames)\n"
         "                                                     ref  labels   mean  max     "
         "mean  max\n";
  for (const NameComparison& n : c.names) {
    std::snprintf(line, sizeof line, "%-26s %8.3f %7.3f %6.3f %5zu %6zu %7.2f %4.0f %8.2f %4.0f\n",
                  n.name.c_str(), n.precision, n.recall, n.f1, n.reference_intervals,
                  n.label_intervals, n.onset.mean, n.onset.max_abs, n.offset.mean,
                  n.offset.max_abs);
    out << line;
  }
  if (c.fps > 0) {
    std::snprintf(line, sizeof line, "one frame is %.3f ms\n", 1000.0 / c.fps);
    out << line;
  }
  for (const std::string& u : c.unmatched) {
    out << "not in the report: " << u << '\n';
  }
}

void write_comparison_json(std::ostream& out, const Comparison& c) {
  nlohmann::ordered_json j;
  j["fps"] = c.fps;
  const double ms = c.fps > 0 ? 1000.0 / c.fps : 0.0;
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const NameComparison& n : c.names) {
    names.push_back({{"name", n.name},
                     {"frames", n.frames},
                     {"precision", n.precision},
                     {"recall", n.recall},
                     {"f1", n.f1},
                     {"true_positive", n.true_positive},
                     {"false_positive", n.false_positive},
                     {"false_negative", n.false_negative},
                     {"reference_intervals", n.reference_intervals},
                     {"label_intervals", n.label_intervals},
                     {"matched_intervals", n.matched_intervals},
                     {"onset_error_frames", error_json(n.onset, 1.0)},
                     {"offset_error_frames", error_json(n.offset, 1.0)},
                     {"onset_error_ms", error_json(n.onset, ms)},
                     {"offset_error_ms", error_json(n.offset, ms)}});
  }
  j["names"] = std::move(names);
  j["unmatched"] = c.unmatched;
  out << json_text(j) << '\n';
}

}  // namespace stillpoint
