#pragma once
// How another detector's contacts agree with stillpoint's, per segment (stillpoint is the
// reference).

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "io/contact_labels.hpp"

namespace stillpoint {

struct SignedError {
  double mean = 0.0;     // signed mean, frames (labels minus reference)
  double max_abs = 0.0;  // largest |error|, frames
};

struct NameComparison {
  std::string name;
  std::size_t frames = 0;
  std::size_t true_positive = 0, false_positive = 0, false_negative = 0;
  double precision = 0.0, recall = 0.0, f1 = 0.0;  // 1 when both have no contact at all
  std::size_t reference_intervals = 0;             // runs of contact frames in stillpoint's report
  std::size_t label_intervals = 0;                 // runs in the other labels: more means chatter
  std::size_t matched_intervals = 0;  // label runs paired with an overlapping reference run
  SignedError onset;                  // start of a matched label run minus the reference's
  SignedError offset;                 // end minus end
};

struct Comparison {
  double fps = 0.0;  // converts frame errors to milliseconds
  std::vector<NameComparison> names;
  std::vector<std::string> unmatched;  // label names with no object in the report
};

// Compares `labels` with `reference` frame by frame, for each label name the reference has.
// A label run is matched to the reference run it overlaps most (each reference run at most
// once). The two have the same frame count (the caller checks it, naming the file that
// differs).
Comparison compare_contacts(const ContactLabels& reference, const ContactLabels& labels);

void write_comparison_text(std::ostream& out, const Comparison& c);
// {"fps": F, "names": [{"name", "frames", "precision", "recall", "f1", "true_positive", ...,
//  "onset_error_frames": {"mean", "max_abs"}, "offset_error_frames": {...},
//  "onset_error_ms": {...}, "offset_error_ms": {...}}], "unmatched": [...]}
void write_comparison_json(std::ostream& out, const Comparison& c);

}  // namespace stillpoint
