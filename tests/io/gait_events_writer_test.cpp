// gait_events and its CSV: strikes and offs from footprints, none at the take's ends.

#include "io/gait_events_writer.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

FootSummary foot(const std::string& name, std::vector<std::pair<std::size_t, std::size_t>> prints) {
  FootSummary f;
  f.foot = name;
  f.prints = std::move(prints);
  return f;
}

TEST(GaitEvents, StrikesAndOffsInFrameOrderNoneAtTheTakesEnds) {
  // Left: planted from the first frame to 20, then 40-60, then 90 to the last frame (99).
  // Right: 10-45, and a one-frame touch at 70.
  const std::vector<FootSummary> feet{foot("LeftFoot", {{0, 20}, {40, 60}, {90, 99}}),
                                      foot("RightFoot", {{10, 45}, {70, 70}})};
  const std::vector<GaitEvent> e = gait_events(feet, 100);
  const std::vector<std::tuple<std::string, bool, std::size_t>> want{
      {"RightFoot", true, 10},  {"LeftFoot", false, 20}, {"LeftFoot", true, 40},
      {"RightFoot", false, 45}, {"LeftFoot", false, 60}, {"RightFoot", true, 70},
      {"RightFoot", false, 70}, {"LeftFoot", true, 90}};
  ASSERT_EQ(e.size(), want.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_EQ(e[k].foot, std::get<0>(want[k])) << k;
    EXPECT_EQ(e[k].strike, std::get<1>(want[k])) << k;
    EXPECT_EQ(e[k].frame, std::get<2>(want[k])) << k;
  }
  // A foot planted all along has no event; one that never touches has none either.
  EXPECT_TRUE(gait_events({foot("LeftFoot", {{0, 99}}), foot("RightFoot", {})}, 100).empty());
}

TEST(GaitEvents, CsvGivesFileFramesAndSeconds) {
  Take take;
  take.frames = 500;
  take.fps = 100.0;
  take.file_first_frame = 63;  // a C3D file's numbering
  std::ostringstream out;
  write_gait_events_csv(out, take, {{"L,FOOT", true, 43}, {"RFOOT", false, 107}});
  EXPECT_EQ(out.str(),
            "foot,event,frame,file_frame,time\n"
            "\"L,FOOT\",strike,43,106,0.42999999999999999\n"
            "RFOOT,off,107,170,1.0700000000000001\n");
}

}  // namespace
}  // namespace stillpoint
