#include "io/bvh_file.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/bvh_test_text.hpp"
#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

using test::small_bvh;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// Parsing `text` must throw an InputError on `line` (0: no line) whose message has `part`.
void expect_error(const std::string& text, std::size_t line, const std::string& part) {
  try {
    parse_bvh(text, "bad.bvh");
    ADD_FAILURE() << "no error; expected: " << part;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.bvh");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
}

TEST(BvhParser, ReadsHierarchyAndMotion) {
  const BvhFile f = parse_bvh(small_bvh(), "ok.bvh");
  ASSERT_EQ(f.joints.size(), 2u);
  EXPECT_EQ(f.joints[0].name, "Hips");
  EXPECT_FALSE(f.joints[0].parent);
  EXPECT_EQ(f.joints[1].name, "Knee");
  EXPECT_EQ(f.joints[1].parent, 0u);
  EXPECT_EQ(f.joints[1].offset, Eigen::Vector3d(0, -10, 0));
  ASSERT_EQ(f.joints[1].end_sites.size(), 1u);
  EXPECT_EQ(f.joints[1].first_channel, 6u);
  EXPECT_EQ(f.channel_count, 9u);
  EXPECT_EQ(f.frames, 2u);
  EXPECT_DOUBLE_EQ(f.frame_time, 0.0333333);
  ASSERT_EQ(f.values.size(), 18u);
  EXPECT_EQ(f.frame(1)[0], 1.0);
  EXPECT_EQ(f.frame(1)[6], 20.0);
}

TEST(BvhParser, ValuesAreDoublePrecision) {
  const BvhFile f = parse_bvh(replace(small_bvh(), "1 20 0", "0.123456789012345 20 0"), "ok.bvh");
  EXPECT_EQ(f.frame(1)[0], 0.123456789012345);
}

TEST(BvhParser, AcceptsCrlfTabsAndSignedNumbers) {
  std::string text;
  for (char c : small_bvh()) {
    if (c == '\n') {
      text += "\r\n";
    } else if (c == ' ') {
      text += '\t';
    } else {
      text += c;
    }
  }
  text = replace(text, "1\t20\t0", "+1\t20\t-0.5e1");
  const BvhFile f = parse_bvh(text, "crlf.bvh");
  EXPECT_EQ(f.frames, 2u);
  EXPECT_EQ(f.frame(1)[0], 1.0);
  EXPECT_EQ(f.frame(1)[2], -5.0);
}

TEST(BvhParser, KeywordsAndChannelNamesInAnyCase) {
  // Exporters and hand edits write "End site", "XPOSITION", "frame time:"; joint names
  // keep their case.
  std::string text = small_bvh("hips");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"HIERARCHY", "hierarchy"},
           {"ROOT", "Root"},
           {"OFFSET 0 0 0", "offset 0 0 0"},
           {"CHANNELS 6", "channels 6"},
           {"Xposition", "XPOSITION"},
           {"Zrotation Xrotation", "zrotation xROTATION"},
           {"JOINT", "joint"},
           {"End Site", "end SITE"},
           {"MOTION", "Motion"},
           {"Frames:", "FRAMES:"},
           {"Frame Time:", "frame time:"}}) {
    text = replace(text, from, to);
  }
  const BvhFile f = parse_bvh(text, "case.bvh");
  const BvhFile g = parse_bvh(small_bvh("hips"), "ok.bvh");
  EXPECT_EQ(f.values, g.values);
  EXPECT_EQ(f.joints[0].name, "hips");
  EXPECT_EQ(f.joints[1].channels, g.joints[1].channels);
  EXPECT_EQ(f.joints[0].channels, g.joints[0].channels);
  EXPECT_EQ(f.joints[1].end_sites, g.joints[1].end_sites);
  expect_error(replace(small_bvh(), "Xposition", "Xpositions"), 5,
               "unknown channel name 'Xpositions'");
}

TEST(BvhParser, AcceptsClassicMacLineEnds) {
  std::string text = small_bvh();
  std::replace(text.begin(), text.end(), '\n', '\r');
  const BvhFile lf = parse_bvh(small_bvh(), "lf.bvh");
  const BvhFile cr = parse_bvh(text, "cr.bvh");
  EXPECT_EQ(cr.frames, lf.frames);
  EXPECT_EQ(cr.values, lf.values);
  ASSERT_EQ(cr.joints.size(), lf.joints.size());
  EXPECT_EQ(cr.joints.back().name, lf.joints.back().name);
  // Errors name the line as in the LF file.
  std::string bad = replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time:x");
  std::replace(bad.begin(), bad.end(), '\n', '\r');
  expect_error(bad, 18, "expected a frame time in seconds, found 'x'");
}

TEST(BvhParser, AcceptsNumbersGluedToFramesAndTime) {
  std::string text = replace(small_bvh(), "Frames: 2", "Frames:2");
  text = replace(text, "Frame Time: 0.0333333", "Frame Time:0.0333333");
  const BvhFile f = parse_bvh(text, "glued.bvh");
  EXPECT_EQ(f.frames, 2u);
  EXPECT_DOUBLE_EQ(f.frame_time, 0.0333333);
  expect_error(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time:x"), 18,
               "expected a frame time in seconds, found 'x'");
}

TEST(BvhParser, AcceptsSeveralRootsAndLeadingDotNumbers) {
  const std::string two_roots = replace(small_bvh(), "MOTION\n",
                                        "ROOT Ball\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition "
                                        "Yposition Zposition\n}\nMOTION\n");
  std::string text = replace(two_roots, "0 20 0 0 0 0 10 0 0", "0 20 0 0 0 0 10 0 0 .5 1 2");
  text = replace(text, "1 20 0 0 0 0 20 0 0", "1 20 0 0 0 0 20 0 0 .5 1 3");
  const BvhFile f = parse_bvh(text, "two.bvh");
  ASSERT_EQ(f.joints.size(), 3u);
  EXPECT_FALSE(f.joints[2].parent);
  EXPECT_EQ(f.channel_count, 12u);
  EXPECT_EQ(f.frame(0)[9], 0.5);
}

TEST(BvhParser, EmptyAndBinaryFiles) {
  expect_error("", 0, "empty file");
  expect_error(" \n\t\r\n", 0, "empty file");
  const char binary[] = "HIERARCHY\nROOT A\n{\0\0\x01";
  expect_error(std::string(binary, sizeof binary - 1), 3, "binary");
  expect_error("\x89PNG\r\n", 1, "expected HIERARCHY");
}

TEST(BvhParser, TruncatedFiles) {
  const std::string full = small_bvh();
  expect_error(full.substr(0, full.find("MOTION")), 16, "unexpected end of file");
  expect_error(full.substr(0, full.find("  JOINT")), 6, "unexpected end of file");
  expect_error(full.substr(0, full.find("Frame Time")), 18, "expected 'Frame'");
  expect_error(full.substr(0, full.find("1 20 0")), 19, "truncated");
  expect_error(full.substr(0, full.rfind(" 0 0\n")), 20,
               "expected 9 values on this frame, found 7");
  expect_error("HIERARCHY\nROOT", 2, "expected a joint name");
  expect_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0", 4,
               "unexpected end of file, expected an OFFSET");
}

TEST(BvhParser, NonNumbersNanAndInf) {
  expect_error(replace(small_bvh(), "1 20 0 0", "1 20 x 0"), 20, "found 'x'");
  expect_error(replace(small_bvh(), "1 20 0 0", "1 nan 0 0"), 20, "finite number");
  expect_error(replace(small_bvh(), "1 20 0 0", "1 20 -inf 0"), 20, "finite number");
  expect_error(replace(small_bvh(), "1 20 0 0", "1 20 1e999 0"), 20, "out of range");
  expect_error(replace(small_bvh(), "1 20 0 0", "1 20 1.5.2 0"), 20, "found '1.5.2'");
  expect_error(replace(small_bvh(), "OFFSET 0 -10 0\n    CHANNELS", "OFFSET 0 abc 0\n    CHANNELS"),
               8, "expected an OFFSET coordinate, found 'abc'");
  expect_error(replace(small_bvh(), "OFFSET 0 0 0", "OFFSET 0 NaN 0"), 4, "finite number");
}

// Positions and offsets beyond kMaxCoordinate would overflow the poses' arithmetic; angles
// of any finite size are rotations.
TEST(BvhParser, CoordinatesBeyondTheLimit) {
  const std::string limit = "magnitude at most 1e12 (file units)";
  expect_error(replace(small_bvh(), "1 20 0 0", "1 2e12 0 0"), 20,
               "expected a position of " + limit + " for channel 2 of 9, found '2e12'");
  // A plain decimal (the parser's fast path).
  expect_error(replace(small_bvh(), "1 20 0 0", "1 20 -1000000000001 0"), 20,
               "for channel 3 of 9, found '-1000000000001'");
  expect_error(
      replace(small_bvh(), "OFFSET 0 -10 0\n    CHANNELS", "OFFSET 0 1e13 0\n    CHANNELS"), 8,
      "expected an OFFSET coordinate of " + limit + ", found '1e13'");
  expect_error(replace(small_bvh(), "      OFFSET 0 -10 0", "      OFFSET -5e300 -10 0"), 12,
               "found '-5e300'");
  const BvhFile edge =
      parse_bvh(replace(small_bvh(), "1 20 0 0 0 0 20", "1e12 20 0 1e300 0 0 -7e200"), "edge.bvh");
  EXPECT_EQ(edge.frame(1)[0], 1e12);
  EXPECT_EQ(edge.frame(1)[3], 1e300);
  EXPECT_EQ(edge.frame(1)[6], -7e200);
}

TEST(BvhParser, FrameCountAndFrameTime) {
  const std::string range = "expected a frame time from 1e-06 to 3600 seconds, found ";
  expect_error(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 0"), 18,
               range + "0 (--fps gives the rate)");
  // With the rate given, the file's is only reported: 0 or any other number not negative.
  EXPECT_EQ(
      parse_bvh(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 0"), "zero.bvh", 1, true)
          .frame_time,
      0.0);
  EXPECT_EQ(parse_bvh(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 1e300"),
                      "slow.bvh", 1, true)
                .frame_time,
            1e300);
  EXPECT_THROW(parse_bvh(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: -0.01"),
                         "negative.bvh", 1, true),
               InputError);
  expect_error(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: -0.01"), 18,
               range + "-0.01");
  // A million frames per second at most (a finer frame time would make frame counts of
  // durations overflow), an hour per frame at most.
  expect_error(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 1e-300"), 18,
               range + "1e-300");
  expect_error(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 1e300"), 18,
               range + "1e+300");
  EXPECT_EQ(
      parse_bvh(replace(small_bvh(), "Frame Time: 0.0333333", "Frame Time: 0.000001"), "fast.bvh")
          .frame_time,
      1e-6);
  expect_error(replace(small_bvh(), "Frames: 2", "Frames: -2"), 17, "non-negative whole number");
  expect_error(replace(small_bvh(), "Frames: 2", "Frames: 0"), 17, "at least one frame");
  expect_error(replace(small_bvh(), "Frames: 2", "Frames: two"), 17, "whole number");
  expect_error(replace(small_bvh(), "Frames: 2", "Frames: 1"), 20, "more lines of motion data");
  expect_error(replace(small_bvh(), "Frames: 2", "Frames: 99999999999999999999999"), 17,
               "whole number");
}

TEST(BvhParser, HugeFrameCountFailsWithoutAllocating) {
  std::string text = replace(small_bvh(), "Frames: 2", "Frames: 1099511627776");
  for (int i = 0; i < 8; ++i) {
    text += "1 20 0 0 0 0 20 0 0\n";
  }
  expect_error(text, 28, "data ends after 10 frames");
}

TEST(BvhParser, ChannelErrors) {
  expect_error(replace(small_bvh(), "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation"), 9,
               "unknown channel name 'Wrotation'");
  expect_error(replace(small_bvh(), "CHANNELS 3 Zrotation Xrotation Yrotation",
                       "CHANNELS 4 Zrotation Xrotation Yrotation"),
               9, "expected 4");
  expect_error(replace(small_bvh(), "CHANNELS 3 Zrotation Xrotation Yrotation",
                       "CHANNELS 2 Zrotation Xrotation Yrotation"),
               9, "more channel names");
  expect_error(
      replace(small_bvh(), "CHANNELS 3 Zrotation Xrotation", "CHANNELS 3 Zrotation Zrotation"), 9,
      "listed twice");
  expect_error(replace(small_bvh(), "CHANNELS 3", "CHANNELS 7"), 9, "channel count from 0 to 6");
  expect_error(replace(small_bvh(), "CHANNELS 3", "CHANNELS x"), 9, "channel count");
  expect_error(replace(small_bvh(), "0 20 0 0 0 0 10 0 0", "0 20 0 0 0 0 10 0 0 7"), 19,
               "found more");
}

TEST(BvhParser, UnbalancedBraces) {
  expect_error(replace(small_bvh(), "    }\n  }\n}\nMOTION", "    }\n  }\nMOTION"), 15,
               "unbalanced braces: expected '}' to close joint 'Hips' opened at line 2");
  expect_error(replace(small_bvh(), "}\nMOTION", "}\n}\nMOTION"), 16, "without a matching '{'");
  expect_error(replace(small_bvh(), "  JOINT Knee\n  {", "  JOINT Knee\n"), 8,
               "expected '{' after joint 'Knee'");
}

TEST(BvhParser, AbsurdNesting) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i < 100000; ++i) {
    text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 0 0\n";
  }
  expect_error(text, 2 + 3 * kBvhMaxDepth, "nested deeper than 256");
}

TEST(BvhParser, StructureErrors) {
  expect_error("HIERARCHY\nMOTION\nFrames: 1\n", 2, "no ROOT");
  expect_error("HIERARCHY\nJOINT A\n", 2, "expected ROOT or MOTION, found 'JOINT'");
  expect_error(replace(small_bvh(), "    OFFSET 0 -10 0\n    CHANNELS", "    CHANNELS"), 13,
               "expected OFFSET in joint 'Knee'");
  expect_error(replace(small_bvh(), "      OFFSET 0 -10 0\n", "      CHANNELS 1 Xrotation\n"), 12,
               "expected OFFSET or '}'");
  expect_error(replace(small_bvh(), "Frames: 2\n", ""), 17, "expected 'Frames:'");
}

TEST(BvhParser, ReadErrorsNameTheFile) {
  try {
    read_bvh("/nonexistent/walk.bvh");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/walk.bvh");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  const test::TempFile tmp(small_bvh());
  EXPECT_EQ(read_bvh(tmp.path()).frames, 2u);
}

// A take big enough to be read in slices: `frames` frames of 9 channels, with an optional
// defect on one line (the middle of the data, where the slices meet, is the hard place).
std::string big_bvh(std::size_t frames, std::size_t defect_frame, const std::string& defect) {
  std::string text = test::small_bvh();
  text = text.substr(0, text.find("Frames:"));
  text += "Frames: " + std::to_string(frames) + "\nFrame Time: 0.008333\n";
  for (std::size_t f = 0; f < frames; ++f) {
    if (f == defect_frame) {
      text += defect;
    }
    for (int k = 0; k < 9; ++k) {
      text += std::to_string(0.001 * static_cast<double>(f) - 0.37 * k) + (k < 8 ? " " : "\n");
    }
  }
  return text;
}

TEST(BvhParser, SlicedReadingGivesTheSameValuesAndErrors) {
  const std::size_t frames = 30000;  // about 2.5 MB: several slices
  const std::string good = big_bvh(frames, frames, "");
  ASSERT_GT(good.size(), std::size_t{2} << 20);
  const BvhFile one = parse_bvh(good, "big.bvh", 1);
  // Line ends, a missing last newline and trailing blank lines do not change the values.
  std::string crlf;
  for (char ch : good) {
    crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  }
  for (const std::string& text :
       {good, good.substr(0, good.size() - 1), good + "\n \n\t\n", crlf}) {
    for (std::size_t threads : {2, 3, 8}) {
      EXPECT_EQ(parse_bvh(text, "big.bvh", threads).values, one.values) << threads;
    }
  }
  // Blank lines are allowed anywhere; a short line, a bad number or an extra frame is the
  // same error, on the same line, whatever the thread count.
  for (const std::string defect : {"\n\n", "1 2 3\n", "1 2 3 4 5 6 7 8 x\n", "1 2 3 4 5 6 7 8 9\n",
                                   "1 2 10000000000000 4 5 6 7 8 9\n"}) {
    const std::string text = big_bvh(frames, frames / 2, defect);
    std::string serial;
    try {
      EXPECT_EQ(parse_bvh(text, "big.bvh", 1).values.size(), one.values.size());
    } catch (const InputError& e) {
      serial = e.what();
    }
    for (std::size_t threads : {2, 8}) {
      std::string sliced;
      try {
        EXPECT_EQ(parse_bvh(text, "big.bvh", threads).values, parse_bvh(text, "big.bvh", 1).values);
      } catch (const InputError& e) {
        sliced = e.what();
      }
      EXPECT_EQ(sliced, serial) << defect;
    }
    EXPECT_EQ(serial.empty(), defect == "\n\n") << serial;
  }
}

}  // namespace
}  // namespace stillpoint

namespace stillpoint {
namespace {

TEST(BvhHeader, ReadsTheHierarchyAndFrameCountWithoutTheMotion) {
  // Longer than the header reader's first 64 KiB, with a defect past them.
  std::string text = test::small_bvh();
  text.replace(text.find("Frames: 2"), 9, "Frames: 100001");
  for (int f = 0; f < 100000; ++f) {
    text += "1.25 20 0 0 0 0 10 0 0\n";
  }
  text += "1 2 oops\n";
  ASSERT_GT(text.size(), std::size_t{1} << 21);
  const test::TempFile file(text);
  const BvhFile header = read_bvh_header(file.path());
  EXPECT_EQ(header.frames, 100001u);
  EXPECT_DOUBLE_EQ(header.frame_time, 0.0333333);
  ASSERT_EQ(header.joints.size(), 2u);
  EXPECT_EQ(header.joints[1].name, "Knee");
  EXPECT_EQ(header.channel_count, 9u);
  EXPECT_TRUE(header.values.empty());
  EXPECT_THROW(read_bvh(file.path()), InputError);  // the whole file has the defect
  // A header the first 64 KiB do not end is read from the whole file.
  std::string long_header = "HIERARCHY\n";
  std::size_t roots = 0;
  while (long_header.size() < (std::size_t{1} << 20) + 100) {
    long_header += "ROOT R" + std::to_string(roots++) +
                   "\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\n";
  }
  long_header += "MOTION\nFrames: 1\nFrame Time: 0.01\n";
  const test::TempFile long_file(long_header);
  const BvhFile many = read_bvh_header(long_file.path());
  EXPECT_EQ(many.frames, 1u);
  EXPECT_EQ(many.joints.size(), roots);
  const test::TempFile broken("HIERARCHY\nROOT A\n{\n");
  EXPECT_THROW(read_bvh_header(broken.path()), InputError);
  // Classic Mac OS line ends: the first 64 KiB hold no LF, and the whole file is read.
  std::string cr = text;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  const test::TempFile cr_file(cr);
  const BvhFile cr_header = read_bvh_header(cr_file.path());
  EXPECT_EQ(cr_header.frames, 100001u);
  EXPECT_EQ(cr_header.joints.size(), 2u);
}

}  // namespace
}  // namespace stillpoint
