// c3d_with_events: the events written are read back, after the file's own, and nothing else
// of the file changes.

#include "io/c3d_event_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "c3d_test_file.hpp"
#include "io/c3d_file.hpp"
#include "io/c3d_parameters.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "io/report_summary.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

constexpr int kProcessors[] = {84, 85, 86};  // Intel, DEC, MIPS

// Two markers over 100 frames at 100 Hz, numbered from 10 in the file, one unseen on frame 3,
// in the format of `processor`.
test::C3dSpec two_markers(int processor = 84) {
  test::C3dSpec s;
  s.processor = processor;
  s.labels = {"LHEE", "RHEE"};
  s.first_frame = 10;
  for (int f = 0; f < 100; ++f) {
    s.frames.push_back({f * 1.0, 2.0, 3.0, 4.0, f * 0.5, 6.0});
  }
  s.frames[3][0] = s.frames[3][1] = s.frames[3][2] = std::nan("");
  return s;
}

// The words of a C3D file, in its processor's format.
C3dWords words_of(const std::string& c3d) {
  const std::size_t params = (static_cast<unsigned char>(c3d[0]) - 1) * 512;
  return {c3d, static_cast<C3dProcessor>(static_cast<unsigned char>(c3d[params + 3]) - 84)};
}

// The parameter section of a C3D file's words.
C3dParameters parameters_of(const C3dWords& words) {
  return C3dParameters(words, (words.u8(0) - 1) * 512 + 4, "w.c3d");
}

// The header's data section block number (1-based).
std::size_t data_block(const std::string& c3d) {
  return words_of(c3d).u16(16);
}

void expect_same_points(const C3dFile& a, const C3dFile& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.rate, b.rate);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), 8 * a.positions.size()), 0);
}

TEST(C3dEventWriter, EventsComeAfterTheFilesOwnTimedFromTheCapturesFirstFrame) {
  for (const int processor : kProcessors) {
    SCOPED_TRACE(processor);
    test::C3dSpec spec = two_markers(processor);
    spec.event_contexts = {"Left"};
    spec.event_labels = {"Foot Strike"};
    spec.event_times = {0.0, 0.2};
    const std::string original = test::c3d_file(spec);
    const std::string written = c3d_with_events(original, "walk.c3d",
                                                {{"Right", "Foot Strike", "stillpoint: RFOOT", 5},
                                                 {"Right", "Foot Off", "stillpoint: RFOOT", 50}});
    const C3dFile before = parse_c3d(original, "walk.c3d");
    const C3dFile after = parse_c3d(written, "walk.c3d");
    expect_same_points(before, after);
    ASSERT_EQ(after.events.size(), 3u);
    EXPECT_EQ(after.events[0].context, "Left");
    EXPECT_EQ(after.events[0].label, "Foot Strike");
    EXPECT_NEAR(after.events[0].time, 0.2, 1e-7);
    // Frame 5 of the file is its frame number 15, 0.14 s after the capture's frame 1.
    EXPECT_EQ(after.events[1].context, "Right");
    EXPECT_EQ(after.events[1].label, "Foot Strike");
    EXPECT_NEAR(after.events[1].time, 0.14, 1e-7);
    EXPECT_EQ(after.events[2].label, "Foot Off");
    EXPECT_NEAR(after.events[2].time, 0.59, 1e-7);
    // The parameters fit the blocks they had: the data section did not move, nor change.
    ASSERT_EQ(written.size(), original.size());
    const std::size_t data = (data_block(original) - 1) * 512;
    EXPECT_EQ(data_block(written), data_block(original));
    EXPECT_TRUE(written.compare(data, std::string::npos, original, data) == 0);
  }
}

TEST(C3dEventWriter, AFileWithoutEventsGetsAnEventGroup) {
  const test::C3dSpec spec = two_markers();
  const std::string original = test::c3d_file(spec);
  ASSERT_TRUE(parse_c3d(original, "walk.c3d").events.empty());
  const C3dFile after =
      parse_c3d(c3d_with_events(original, "walk.c3d", {{"Left", "Foot Off", "", 99}}), "walk.c3d");
  ASSERT_EQ(after.events.size(), 1u);
  EXPECT_EQ(after.events[0].context, "Left");
  EXPECT_NEAR(after.events[0].time, 1.08, 1e-6);
  expect_same_points(parse_c3d(original, "walk.c3d"), after);
}

// 200 events with descriptions long enough that the parameters outgrow their blocks.
std::vector<C3dEventToWrite> many_events() {
  std::vector<C3dEventToWrite> many;
  for (std::size_t k = 0; k < 200; ++k) {
    many.push_back({k % 2 ? "Right" : "Left", "Foot Strike",
                    "stillpoint: a description long enough to need blocks " + std::to_string(k),
                    k % 100});
  }
  return many;
}

// Many events outgrow the parameter section's blocks: the data moves by whole blocks, and the
// header's data block number follows.
TEST(C3dEventWriter, TheDataMovesWhenTheParametersGrow) {
  for (const int processor : kProcessors) {
    SCOPED_TRACE(processor);
    const std::string original = test::c3d_file(two_markers(processor));
    const std::string written = c3d_with_events(original, "walk.c3d", many_events());
    ASSERT_GT(written.size(), original.size());
    EXPECT_EQ((written.size() - original.size()) % 512, 0u);
    const std::size_t moved = (written.size() - original.size()) / 512;
    EXPECT_EQ(data_block(written), data_block(original) + moved);
    EXPECT_TRUE(written.compare((data_block(written) - 1) * 512, std::string::npos, original,
                                (data_block(original) - 1) * 512) == 0);
    const C3dFile after = parse_c3d(written, "walk.c3d");
    expect_same_points(parse_c3d(original, "walk.c3d"), after);
    ASSERT_EQ(after.events.size(), 200u);
    EXPECT_EQ(after.events[199].context, "Right");
    EXPECT_NEAR(after.events[199].time, (10.0 + 99.0 - 1.0) / 100.0, 1e-6);
    // Written again, the file's 200 events come first, each of their bytes as it was.
    const std::string again = c3d_with_events(written, "walk.c3d", {{"General", "Left-FP", "", 0}});
    const C3dFile read_again = parse_c3d(again, "w.c3d");
    ASSERT_EQ(read_again.events.size(), 201u);
    EXPECT_EQ(read_again.events[200].label, "Left-FP");
    const auto times = [](const std::string& c3d) {
      const C3dWords w = words_of(c3d);
      const C3dParameters p = parameters_of(w);
      const C3dParameterEntry* t = p.find("EVENT", "TIMES");
      return t != nullptr ? std::string(w.bytes.substr(t->data, t->bytes)) : std::string();
    };
    EXPECT_EQ(times(again).substr(0, 8 * 200), times(written));
  }
}

// A file of no markers (a fuzzed one's: the read-back check compared its empty points with
// memcmp of a null pointer, undefined behaviour that UBSan reports) still gets its events.
TEST(C3dEventWriter, AFileWithoutMarkersGetsItsEvents) {
  test::C3dSpec spec;
  spec.frames.assign(20, {});
  const std::string original = test::c3d_file(spec);
  ASSERT_TRUE(parse_c3d(original, "empty.c3d").positions.empty());
  const C3dFile after = parse_c3d(
      c3d_with_events(original, "empty.c3d", {{"Left", "Foot Strike", "", 2}}), "empty.c3d");
  EXPECT_EQ(after.frames, 20u);
  ASSERT_EQ(after.events.size(), 1u);
  EXPECT_NEAR(after.events[0].time, 0.02, 1e-7);
}

// A file numbered from frame 0: its first frame is 1 / rate before the capture's frame 1, and
// the take loader puts the event back on it (a frame count once wrapped round there).
TEST(C3dEventWriter, AFileNumberedFromFrame0HasAnEventBeforeFrame1) {
  test::C3dSpec spec = two_markers();
  spec.first_frame = 0;
  const std::string written =
      c3d_with_events(test::c3d_file(spec), "zero.c3d", {{"Left", "Foot Strike", "", 0}});
  const C3dFile after = parse_c3d(written, "zero.c3d");
  ASSERT_EQ(after.events.size(), 1u);
  EXPECT_NEAR(after.events[0].time, -0.01, 1e-7);
  const test::TempFile file(written, "zero.c3d");
  const Take take = load_take({file.path()});
  ASSERT_EQ(take.labelled_events.size(), 1u);
  EXPECT_EQ(take.labelled_events[0].frame, std::optional<std::size_t>(0));
}

TEST(C3dEventWriter, FilesItCannotWriteAreAnError) {
  test::C3dSpec spec = two_markers();
  std::vector<C3dEventToWrite> too_many(256, {"Left", "Foot Strike", "", 1});
  try {
    c3d_with_events(test::c3d_file(spec), "walk.c3d", too_many);
    ADD_FAILURE() << "256 events written";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "walk.c3d");
    EXPECT_NE(e.message().find("256 events, expected at most 255"), std::string::npos);
  }
  // A rate so small that the event's time is beyond a float (a fuzzed file's).
  test::C3dSpec slow = two_markers();
  slow.rate = 1e-38;
  try {
    c3d_with_events(test::c3d_file(slow), "slow.c3d", {{"Left", "Foot Strike", "", 1}});
    ADD_FAILURE() << "an event beyond a float written";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("expected one a C3D float holds"), std::string::npos);
  }
  EXPECT_THROW(c3d_with_events("not a C3D file", "x.c3d", {}), InputError);
}

// POINT:DATA_START of a written file, as the reader counts it.
std::size_t data_start_parameter(const std::string& c3d) {
  const C3dWords words = words_of(c3d);
  const C3dParameters params = parameters_of(words);
  const C3dParameterEntry* p = params.find("POINT", "DATA_START");
  return p != nullptr ? c3d_count(words, *p).value_or(0) : 0;
}

// POINT:DATA_START is a count, read unsigned as the reader does: data from block 33 000 on
// (beyond a signed 16-bit word) moves, and the parameter follows it in its own type.
TEST(C3dEventWriter, TheDataStartParameterMovesInItsOwnType) {
  for (const auto& [type, processor] : {std::pair{2, 84}, {4, 84}, {2, 86}, {4, 85}, {4, 86}}) {
    SCOPED_TRACE(processor);
    test::C3dSpec spec = two_markers(processor);
    spec.data_start_type = type;
    spec.spare_blocks = 33000;
    const std::string original = test::c3d_file(spec);
    ASSERT_GT(data_block(original), 32767u);
    ASSERT_EQ(data_start_parameter(original), data_block(original));
    const std::string written = c3d_with_events(original, "far.c3d", many_events());
    const std::size_t moved = (written.size() - original.size()) / 512;
    ASSERT_GT(moved, 0u) << type;
    EXPECT_EQ(data_block(written), data_block(original) + moved) << type;
    EXPECT_EQ(data_start_parameter(written), data_block(written)) << type;
    const C3dFile after = parse_c3d(written, "far.c3d");
    expect_same_points(parse_c3d(original, "far.c3d"), after);
    EXPECT_EQ(after.events.size(), 200u) << type;
  }
  // A byte holds blocks up to 255: data at block 255 cannot move.
  test::C3dSpec spec = two_markers();
  spec.data_start_type = 1;
  spec.spare_blocks = 252;
  const std::string original = test::c3d_file(spec);
  ASSERT_EQ(data_start_parameter(original), 255u);
  try {
    c3d_with_events(original, "byte.c3d", many_events());
    ADD_FAILURE() << "a data start of 256 blocks written in a byte";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("POINT:DATA_START moved to block 2"), std::string::npos)
        << e.message();
    EXPECT_NE(e.message().find("expected one its type holds (at most 255)"), std::string::npos);
  }
  // One event fits the blocks there are: nothing moves.
  const std::string one = c3d_with_events(original, "byte.c3d", {{"Left", "Foot Off", "", 3}});
  EXPECT_EQ(one.size(), original.size());
  EXPECT_EQ(parse_c3d(one, "byte.c3d").events.size(), 1u);
}

// The shared gait walk: its 17 labelled events and the strikes and offs found, read back as a
// take: each found one on its frame.
TEST(C3dEventWriter, TheSharedWalkGetsTheEventsFoundBesideItsOwn) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const std::string path = dir + "/c3dorg_pyCGM2_CGM24_Walking01_events.c3d";
  const Take take = load_take({path});
  const Detection d = detect_constraints(take, DetectionSettings{});
  std::vector<C3dEventToWrite> found;
  for (const FootSummary& f : summarize(take, d.constraints).feet) {
    for (const auto& [first, last] : f.prints) {
      found.push_back({name_side(f.foot) == 'L' ? "Left" : "Right", "Foot Strike", "", first});
    }
  }
  ASSERT_GE(found.size(), 8u);
  const test::TempFile out(c3d_with_events(file_bytes(path, "a C3D file"), path, found),
                           "walk_events.c3d");
  const Take back = load_take({out.path()});
  ASSERT_EQ(back.labelled_events.size(), take.labelled_events.size() + found.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    const LabelledEvent& e = back.labelled_events[take.labelled_events.size() + k];
    EXPECT_EQ(e.context, found[k].context);
    EXPECT_EQ(e.frame, std::optional<std::size_t>(found[k].frame)) << k;
  }
  // Enough events to outgrow the file's parameter blocks: its data moves, read back the same
  // (c3d_with_events checks every point of every frame).
  const std::string bytes = file_bytes(path, "a C3D file");
  const std::vector<C3dEventToWrite> many(
      kMaxC3dEvents - take.labelled_events.size(),
      {"Left", "Foot Strike", "stillpoint: enough text to need more blocks than the file has", 1});
  const std::string grown = c3d_with_events(bytes, path, many);
  EXPECT_GT(grown.size(), bytes.size());
  EXPECT_EQ(parse_c3d(grown, path).events.size(), kMaxC3dEvents);
  // And a file of another lab (Vicon Nexus 2.4, analog EMG beside the markers), grown too.
  const std::string box = dir + "/ezc3d_vicon_box_and_right_arm.c3d";
  const std::string box_bytes = file_bytes(box, "a C3D file");
  EXPECT_EQ(parse_c3d(c3d_with_events(box_bytes, box, many), box).events.size(), many.size());
  ASSERT_EQ(back.objects.size(), take.objects.size());
  for (std::size_t o = 0; o < take.objects.size(); ++o) {
    EXPECT_EQ(back.objects[o].world.size(), take.objects[o].world.size());
    for (std::size_t f = 0; f < take.frames; f += 50) {
      EXPECT_EQ(back.objects[o].world[f].translation, take.objects[o].world[f].translation);
    }
  }
}

}  // namespace
}  // namespace stillpoint
