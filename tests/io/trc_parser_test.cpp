#include "io/trc_parser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/c3d_test_file.hpp"
#include "io/input_error.hpp"
#include "io/trc_test_text.hpp"

namespace stillpoint {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// As OpenSim writes it: tabs, names over three cells, the coordinates' line, a blank line.
// Frame 11's RTOE is not seen (empty cells), frame 12's LHEE is NaN and its RTOE cells are
// left off the end of the row.
const char* const kOpenSimStyle =
    "PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
    "OrigNumFrames\n"
    "60.00\t60.00\t3\t2\tmm\t60.00\t10\t3\n"
    "Frame#\tTime\tLHEE\t\t\tRTOE\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "10\t0.000\t1.5\t-2.25\t30\t100\t200\t300\n"
    "11\t0.017\t1.5\t-2.25\t31\t\t\t\n"
    "12\t0.033\tNaN\tNaN\tNaN\n";

TEST(TrcParser, ReadsOpenSimsLayout) {
  const C3dFile f = parse_trc(kOpenSimStyle, "walk.trc");
  // With a UTF-8 byte order mark, as Windows tools write one: the same.
  EXPECT_EQ(parse_trc("\xEF\xBB\xBF" + std::string(kOpenSimStyle), "walk.trc").positions.size(),
            f.positions.size());
  EXPECT_EQ(f.path, "walk.trc");
  ASSERT_EQ(f.labels, (std::vector<std::string>{"LHEE", "RTOE"}));
  EXPECT_TRUE(f.derived.empty());
  EXPECT_EQ(f.rate, 60.0);
  EXPECT_EQ(f.units, "mm");
  EXPECT_EQ(f.first_frame, 10u);
  EXPECT_EQ(f.frames, 3u);
  EXPECT_EQ(f.up, (std::array<double, 3>{0.0, 0.0, 0.0}));  // a TRC file does not say
  EXPECT_EQ(f.at(0, 0)[0], 1.5);
  EXPECT_EQ(f.at(0, 0)[1], -2.25);
  EXPECT_EQ(f.at(0, 1)[2], 300.0);
  EXPECT_EQ(f.at(1, 0)[2], 31.0);
  EXPECT_TRUE(std::isnan(f.at(1, 1)[0]));
  EXPECT_TRUE(std::isnan(f.at(2, 0)[1]));
  EXPECT_TRUE(std::isnan(f.at(2, 1)[2]));
}

// Cortex and hand-made files: spaces, no coordinates' line, Windows or classic Mac line ends,
// CameraRate without DataRate, fewer names than NumMarkers.
TEST(TrcParser, SpacesLineEndsAndMissingParts) {
  const std::string spaces =
      "PathFileType 4 (X/Y/Z) t.trc\n"
      "CameraRate NumFrames NumMarkers Units\n"
      "120 2 2 m\n"
      "Frame# Time A\n"
      "1 0 0.5 0.25 1e-3 7 8 9\n"
      "2 0.0083 0.5 0.25 2e-3\n";
  for (const char* eol : {"\n", "\r\n", "\r"}) {
    std::string text = spaces;
    for (std::size_t at = text.find('\n'); at != std::string::npos;
         at = text.find('\n', at + std::string(eol).size())) {
      text.replace(at, 1, eol);
    }
    SCOPED_TRACE(testing::PrintToString(eol));
    const C3dFile f = parse_trc(text, "t.trc");
    EXPECT_EQ(f.rate, 120.0);
    EXPECT_EQ(f.units, "m");
    ASSERT_EQ(f.labels, (std::vector<std::string>{"A", "marker2"}));
    EXPECT_EQ(f.first_frame, 1u);
    EXPECT_EQ(f.at(0, 0)[2], 1e-3);
    EXPECT_EQ(f.at(0, 1)[1], 8.0);
    EXPECT_EQ(f.at(1, 0)[2], 2e-3);
    EXPECT_TRUE(std::isnan(f.at(1, 1)[0]));  // a short row: the last marker not seen
  }
}

// Coordinates beyond kMaxCoordinate and infinities are no measurement: the marker is not seen.
TEST(TrcParser, CoordinatesBeyondTheLimitAreNotSeen) {
  const C3dFile f = parse_trc(
      "PathFileType\t4\n"
      "DataRate\tNumFrames\tNumMarkers\tUnits\n"
      "100\t2\t1\tmm\n"
      "Frame#\tTime\tA\n"
      "1\t0\t1e13\t0\t0\n"
      "2\t0.01\tinf\t0\t0\n",
      "t.trc");
  EXPECT_TRUE(std::isnan(f.at(0, 0)[0]));
  EXPECT_TRUE(std::isnan(f.at(1, 0)[1]));
}

// A C3D file's markers written as TRC read back bit for bit, in either cell separator.
TEST(TrcParser, MarkersOfAC3dFileReadBackExactly) {
  test::C3dSpec spec;
  spec.labels = {"heel", "toe", "LHipAngles"};
  spec.angles = {"LHipAngles"};
  spec.first_frame = 7;
  spec.rate = 120.0;
  for (int j = 0; j < 5; ++j) {
    const double t = 0.1 * j;
    spec.frames.push_back({std::sin(t) * 1000.0, -2.25 + t, 3.0 / 7.0, j == 2 ? kNan : t * t,
                           j == 2 ? kNan : 20.0, j == 2 ? kNan : 1e-5 * j, 5.0, 6.0, 7.0});
  }
  const C3dFile c3d = parse_c3d(test::c3d_file(spec), "t.c3d");
  for (const bool tabs : {true, false}) {
    SCOPED_TRACE(tabs);
    const C3dFile trc = parse_trc(test::trc_text(c3d, {tabs, "\r\n"}), "t.trc");
    ASSERT_EQ(trc.labels, (std::vector<std::string>{"heel", "toe"}));
    EXPECT_EQ(trc.first_frame, 7u);
    EXPECT_EQ(trc.frames, 5u);
    EXPECT_EQ(trc.rate, 120.0);
    for (std::size_t j = 0; j < 5; ++j) {
      for (std::size_t p = 0; p < 2; ++p) {
        for (int a = 0; a < 3; ++a) {
          const double want = c3d.at(j, p)[a];
          const double got = trc.at(j, p)[a];
          EXPECT_TRUE(std::isnan(want) ? std::isnan(got) : got == want) << j << ' ' << p;
        }
      }
    }
  }
}

// Each malformed file is one InputError naming the file, the line and what was expected.
TEST(TrcParser, MalformedFilesNameTheLineAndWhatWasExpected) {
  const std::string head =
      "PathFileType\t4\n"
      "DataRate\tNumFrames\tNumMarkers\tUnits\n";
  const std::string names = "Frame#\tTime\tA\t\t\tB\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n";
  const std::string rows = "1\t0\t1\t2\t3\t4\t5\t6\n2\t0.01\t1\t2\t3\t4\t5\t6\n";
  struct Case {
    std::string text;
    std::size_t line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"", 1, "expected a TRC file's first line"},
      {"HIERARCHY\nROOT Hips\n", 1, "starts 'HIERARCHY', expected a TRC file's first line"},
      {"PathFileType\t4\n", 2, "the file ends, expected the header's names"},
      {head + "100\t2\t2\n" + names + rows, 3, "has no Units value"},
      {head + "-5\t2\t2\tmm\n" + names + rows, 3,
       "DataRate is '-5', expected a positive number of frames per second"},
      {head + "0\t2\t2\tmm\n" + names + rows, 3,
       "DataRate is '0', expected a positive number of frames per second (--fps gives the rate)"},
      {head + "100\t0\t2\tmm\n" + names + rows, 3, "NumFrames is '0', expected a whole number"},
      {head + "100\t2\t2.5\tmm\n" + names + rows, 3, "NumMarkers is '2.5', expected a whole"},
      {head + "100\t2000000000\t2000000\tmm\n" + names + rows, 3,
       "more marker-frames than the file's"},
      {head + "100\t2\t2\tmm\n" + "Time\tA\n", 4, "starts 'Time', expected the marker names"},
      {head + "100\t2\t1\tmm\n" + names + rows, 4,
       "names 2 markers, expected at most NumMarkers (1)"},
      {head + "100\t2\t2\tmm\n" + names + "1\t0\t1\t2\t3\t4\t5\t6\t7\n", 6,
       "has 7 coordinates, expected at most 3 per marker (6)"},
      {head + "100\t2\t2\tmm\n" + names + "1\t0\t1\t2\t3\t4\tfive\t6\n", 6,
       "B's Y is 'five', expected a number"},
      {head + "100\t2\t2\tmm\n" + names + "1\t0\n3\t0.02\n", 7, "Frame# is 3, expected 2"},
      {head + "100\t2\t2\tmm\n" + names + "x\t0\n", 6, "Frame# is 'x', expected a whole"},
      {head + "100\t2\t2\tmm\n" + names + "1\tnoon\n", 6, "Time is 'noon', expected seconds"},
      {head + "100\t2\t2\tmm\n" + names + "1\t0\n", 6,
       "the file ends after 1 frames, expected NumFrames (2)"},
      {head + "100\t2\t2\tmm\n" + names + rows + "3\t0.02\n", 8,
       "is a frame more than NumFrames (2)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_trc(c.text, "bad.trc");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.trc");
      EXPECT_EQ(e.line(), c.line);
      EXPECT_NE(e.message().find(c.says), std::string::npos) << e.message();
    }
  }
  // With the rate given (--fps), a DataRate of 0 (unknown) is read as written; -5 is not.
  EXPECT_EQ(parse_trc(head + "0\t2\t2\tmm\n" + names + rows, "zero.trc", true).rate, 0.0);
  EXPECT_THROW(parse_trc(head + "-5\t2\t2\tmm\n" + names + rows, "negative.trc", true), InputError);
}

}  // namespace
}  // namespace stillpoint
