// The labelled gait events of a real over-ground walk (../shared/data/mocap, skipped when
// absent; events from MANIFEST.md) against those stillpoint reports (`--format events`):
// each foot strike starts, and each foot off ends, a footprint of that foot; and the force
// plate's loaded frames are one foot's footprint.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/gait_events_writer.hpp"
#include "io/labelled_event_match.hpp"
#include "io/report_summary.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

TEST(GaitEvents, FootStrikesAndFootOffsBoundTheFeetsConstraints) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take = load_take({dir + "/c3dorg_pyCGM2_CGM24_Walking01_events.c3d"});
  ASSERT_EQ(take.frames, 493u);
  EXPECT_EQ(take.file_first_frame, 63u);
  DetectionSettings settings;
  settings.references = {"world"};
  const Detection d = detect_constraints(take, settings);
  // Seconds since the capture's start (frame 1) at 100 Hz, to the take's 0-based frames.
  const auto row = [&](double t) {
    return static_cast<long>(std::lround(t * 100.0)) + 1 - static_cast<long>(take.file_first_frame);
  };
  struct Event {
    char side;
    bool strike;
    double t;
  };
  const std::vector<Event> events{{'R', true, 1.08},  {'R', true, 2.20},  {'R', true, 3.33},
                                  {'R', true, 4.38},  {'R', true, 5.42},  {'L', false, 1.19},
                                  {'L', false, 2.27}, {'L', false, 3.38}, {'L', false, 4.42},
                                  {'L', true, 1.59},  {'L', true, 2.732}, {'L', true, 3.80},
                                  {'L', true, 4.84},  {'R', false, 1.70}, {'R', false, 2.78},
                                  {'R', false, 3.87}, {'R', false, 4.92}};
  // Each foot's footprints, as the reports count them (report_summary.hpp: the CGM 2.4 foot
  // segment with its side's foot markers and segments), and the events from them.
  const ReportSummary summary = summarize(take, d.constraints);
  ASSERT_EQ(summary.feet.size(), 2u);
  const std::vector<GaitEvent> found = gait_events(summary.feet, take.frames);
  std::vector<long> onsets[2], offsets[2];
  for (const int side : {0, 1}) {
    const FootSummary& foot = summary.feet[side];
    ASSERT_EQ(foot.foot, std::string(1, "LR"[side]) + "FOOT_CGM_2.4");
    for (const GaitEvent& e : found) {
      if (e.foot == foot.foot) {
        (e.strike ? onsets : offsets)[side].push_back(static_cast<long>(e.frame));
      }
    }
    // One stance per step: five for the right foot, five for the left (both cut by the take).
    EXPECT_EQ(foot.footprints(), 5u) << "LR"[side];
    // The stance share of a walking gait cycle (docs/experiments.md: 62 % and 54 %).
    EXPECT_EQ(
        std::lround(100.0 * static_cast<double>(foot.frames()) / static_cast<double>(take.frames)),
        side == 0 ? 62 : 54);
  }
  long worst = 0, total = 0;
  for (const Event& e : events) {
    const long frame = row(e.t);
    long best = 1000000;  // signed: detected minus labelled
    for (const long at : (e.strike ? onsets : offsets)[e.side == 'L' ? 0 : 1]) {
      if (std::labs(at - frame) < std::labs(best)) {
        best = at - frame;
      }
    }
    std::printf("%c foot %s at frame %ld: contact %s %+ld frames\n", e.side,
                e.strike ? "strike" : "off", frame, e.strike ? "onset" : "end", best);
    worst = std::max(worst, std::labs(best));
    total += std::labs(best);
  }
  // Within 80 ms each and 30 ms on average, at 100 Hz.
  EXPECT_LE(worst, 8);
  // The reports' own matching (labelled_event_match.hpp) finds the same: every labelled foot
  // strike and off (not the General one) with an error the loop above found.
  ASSERT_EQ(take.labelled_events.size(), events.size() + 1);
  const std::vector<LabelledEventMatch> matches = match_labelled_events(take, found);
  ASSERT_EQ(matches.size(), events.size());
  long matched_total = 0;
  for (const LabelledEventMatch& m : matches) {
    ASSERT_TRUE(m.found);
    const long error =
        static_cast<long>(*m.found) - static_cast<long>(*take.labelled_events[m.labelled].frame);
    EXPECT_LE(std::labs(error), 8);
    matched_total += std::labs(error);
  }
  EXPECT_EQ(matched_total, total);
  EXPECT_LE(static_cast<double>(total) / static_cast<double>(events.size()), 3.0);

  // The force plate, a second and independent signal: while it is loaded, one foot is in
  // contact, from within 50 ms of the load's onset to within 50 ms of its end.
  ASSERT_EQ(take.force_plates.size(), 1u);
  const auto spans = take.force_plates[0].loaded(20.0);
  ASSERT_EQ(spans.size(), 1u);
  bool matched = false;
  for (const int side : {0, 1}) {
    for (const auto& [first, last] : summary.feet[side].prints) {
      const long onset_error = static_cast<long>(first) - static_cast<long>(spans[0].first);
      const long end_error = static_cast<long>(last) - static_cast<long>(spans[0].second);
      if (std::labs(onset_error) <= 5 && std::labs(end_error) <= 5) {
        std::printf("plate loaded %zu-%zu: %c foot in contact %zu-%zu\n", spans[0].first,
                    spans[0].second, "LR"[side], first, last);
        matched = true;
      }
    }
  }
  EXPECT_TRUE(matched);
}

// The same walk with its markers alone, as a lab without the model's outputs has it: the
// heel, toe, metatarsal and ankle markers of each side make that side's foot (feet_of). Also
// with the markers named as OpenSim's marker sets name them (L.Heel, L.Toe.Tip, L.MT5,
// L.Ankle.Lat...), as a TRC file for OpenSim gives them: the same feet and events.
TEST(GaitEvents, MarkersAloneGiveTheLabelledEvents) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  Take take = load_take({dir + "/c3dorg_pyCGM2_CGM24_Walking01_events.c3d"});
  const auto segment = [](const Object& o) {
    for (const char* s : {"PEL", "LFE", "LTI", "LFO", "LTO", "RFE", "RTI", "RFO", "RTO"}) {
      if (o.name == s) {
        return true;
      }
    }
    return o.name.find("_CGM") != std::string::npos;
  };
  take.objects.erase(std::remove_if(take.objects.begin(), take.objects.end(), segment),
                     take.objects.end());
  ASSERT_EQ(take.objects.size(), 28u);  // the markers
  Take opensim = take;
  const std::vector<std::pair<std::string, std::string>> renames = {
      {"HEE", "Heel"}, {"TOE", "Toe.Tip"},  {"ANK", "Ankle.Lat"},   {"FMH", "MT1"},
      {"VMH", "MT5"},  {"KNE", "Knee.Lat"}, {"THI", "Thigh.Upper"}, {"TIB", "Shank.Upper"},
      {"ASI", "ASIS"}, {"PSI", "PSIS"}};
  std::size_t renamed = 0;
  for (Object& o : opensim.objects) {
    for (const auto& [code, name] : renames) {
      if (o.name.size() == 4 && o.name.substr(1) == code) {
        o.name = o.name.substr(0, 1) + "." + name;
        ++renamed;
      }
    }
  }
  EXPECT_GE(renamed, 20u);
  DetectionSettings settings;
  settings.references = {"world"};
  const auto events = [&](const Take& t) {
    const Detection d = detect_constraints(t, settings);
    const ReportSummary summary = summarize(t, d.constraints);
    EXPECT_EQ(summary.feet.size(), 2u);
    std::vector<std::size_t> parts;
    for (const FootSummary& f : summary.feet) {
      parts.insert(parts.end(), f.parts.begin(), f.parts.end());
      parts.push_back(t.objects.size());  // between the feet
    }
    return std::make_pair(match_labelled_events(t, gait_events(summary.feet, t.frames)), parts);
  };
  const auto [matches, parts] = events(take);
  const auto [opensim_matches, opensim_parts] = events(opensim);
  EXPECT_EQ(opensim_parts, parts);
  ASSERT_EQ(matches.size(), 17u);
  ASSERT_EQ(opensim_matches.size(), 17u);
  long worst = 0, total = 0;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    const LabelledEventMatch& m = matches[k];
    ASSERT_TRUE(m.found);
    EXPECT_EQ(opensim_matches[k].found, m.found);
    const LabelledEvent& e = take.labelled_events[m.labelled];
    const long error = static_cast<long>(*m.found) - static_cast<long>(*e.frame);
    std::printf("%s %s at frame %zu: found %+ld frames\n", e.context.c_str(), e.label.c_str(),
                *e.frame, error);
    worst = std::max(worst, std::labs(error));
    total += std::labs(error);
  }
  // Within 100 ms each and 35 ms on average (measured: 90 and 29 ms; the markers come to
  // rest a little after the foot strikes, the left heel's 50 to 90 ms after).
  EXPECT_LE(worst, 10);
  EXPECT_LE(static_cast<double>(total) / static_cast<double>(matches.size()), 3.5);
}

// Running stances are shorter than the default minimum duration (docs/tolerances.md): the
// Bandai run's toes hold still for 0.10 to 0.13 s, and the default finds its footprints on
// the left foot only, 3; with a minimum of 0.1 s, 4 and 3.
TEST(GaitEvents, RunningStancesNeedAShorterMinimumDuration) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take = load_take({dir + "/bandai2_run_normal_001.bvh"});
  for (const double min_duration : {0.15, 0.1}) {
    DetectionSettings settings;
    settings.min_duration = min_duration;
    const ReportSummary s = summarize(take, detect_constraints(take, settings).constraints);
    ASSERT_EQ(s.feet.size(), 2u);
    EXPECT_EQ(s.feet[0].foot, "Foot_L");
    EXPECT_EQ(s.feet[0].footprints(), min_duration > 0.12 ? 3u : 4u);
    EXPECT_EQ(s.feet[1].footprints(), min_duration > 0.12 ? 0u : 3u);
  }
}

}  // namespace
}  // namespace stillpoint
