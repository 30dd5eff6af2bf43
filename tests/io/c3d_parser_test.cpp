#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "io/c3d_file.hpp"
#include "io/c3d_test_file.hpp"
#include "io/input_error.hpp"

namespace stillpoint {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

test::C3dSpec two_markers() {
  test::C3dSpec s;
  s.labels = {"heel", "toe", "LHipAngles"};
  s.angles = {"LHipAngles"};
  s.frames = {{1.5, -2.25, 3.0, 10.0, 20.0, 30.0, 5.0, 6.0, 7.0},
              {1.5, -2.25, 3.5, kNan, kNan, kNan, 5.0, 6.0, 7.0}};
  s.rate = 120.0;
  s.analog_words = 6;
  return s;
}

// The same file in every processor format and in both data types reads the same.
TEST(C3dParser, EveryProcessorFormatAndDataType) {
  for (const int processor : {84, 85, 86}) {
    for (const double scale : {-0.1, 0.25}) {
      test::C3dSpec spec = two_markers();
      spec.processor = processor;
      spec.scale = scale;
      const C3dFile f = parse_c3d(test::c3d_file(spec), "t.c3d");
      SCOPED_TRACE(processor);
      SCOPED_TRACE(scale);
      ASSERT_EQ(f.points(), 3u);
      EXPECT_EQ(f.labels[0], "heel");
      EXPECT_EQ(f.labels[2], "LHipAngles");
      EXPECT_EQ(f.derived, std::vector<std::string>{"LHipAngles"});
      EXPECT_EQ(f.frames, 2u);
      EXPECT_EQ(f.first_frame, 1u);
      EXPECT_EQ(f.rate, 120.0);
      EXPECT_EQ(f.units, "mm");
      EXPECT_EQ(f.up, (std::array<double, 3>{0.0, 0.0, 1.0}));  // Y_SCREEN "+Z"
      // Floats and multiples of 0.25 are exact.
      EXPECT_EQ(f.at(0, 0)[0], 1.5);
      EXPECT_EQ(f.at(0, 0)[1], -2.25);
      EXPECT_EQ(f.at(1, 0)[2], 3.5);
      EXPECT_EQ(f.at(0, 1)[2], 30.0);
      EXPECT_TRUE(std::isnan(f.at(1, 1)[0]));  // negative residual: not seen
      EXPECT_EQ(f.at(1, 2)[1], 6.0);
    }
  }
}

// Coordinates beyond kMaxCoordinate (io/coordinate_limit.hpp) are no measurement: the
// marker is not seen on that frame, as with a negative residual.
TEST(C3dParser, CoordinatesBeyondTheLimitAreNotSeen) {
  test::C3dSpec spec = two_markers();
  spec.scale = -1.0;  // floats
  spec.frames[0][4] = 3e20;
  spec.frames[1][0] = -2e12;
  spec.frames[1][3] = 10.0;
  spec.frames[1][4] = 1e12;  // within the limit as a float: seen
  spec.frames[1][5] = 30.0;
  const C3dFile f = parse_c3d(test::c3d_file(spec), "t.c3d");
  EXPECT_TRUE(std::isnan(f.at(0, 1)[0]));
  EXPECT_TRUE(std::isnan(f.at(1, 0)[2]));
  EXPECT_EQ(f.at(0, 0)[0], 1.5);
  EXPECT_EQ(f.at(1, 1)[1], 999999995904.0);  // 1e12 as a float
}

// A type-2 force plate on channels 1-6 of 7, two analog samples per frame: its vertical load
// is the mean |Fz| of the frame's samples, offset and scale applied.
TEST(C3dParser, ForcePlateLoadsFromTheirAnalogChannels) {
  for (const double scale : {-0.1, 0.25}) {
    test::C3dSpec spec = two_markers();
    spec.scale = scale;
    spec.analog_channels = 7;
    spec.analog_words = 14;
    spec.analog_scale = 2.0;
    spec.analog_offset = 10;
    // Fz (channel 3) raw 10 and 10 on frame 0 (no load), -190 and -390 on frame 1.
    spec.analog = {{0, 0, 10, 0, 0, 0, 5, 0, 0, 10, 0, 0, 0, 5},
                   {0, 0, -190, 0, 0, 0, 5, 0, 0, -390, 0, 0, 0, 5}};
    spec.plate_type = 2;
    spec.plate_channels = {1, 2, 3, 4, 5, 6};
    const C3dFile f = parse_c3d(test::c3d_file(spec), "plate.c3d");
    SCOPED_TRACE(scale);
    ASSERT_EQ(f.plate_loads.size(), 1u);
    EXPECT_EQ(f.plate_numbers, std::vector<std::size_t>{1});
    EXPECT_EQ(f.plate_loads[0], (std::vector<double>{0.0, 600.0}));  // (200 + 400) * 2 / 2
    // A plate on channels the file does not have is left out.
    spec.plate_channels = {1, 2, 9, 4, 5, 6};
    EXPECT_TRUE(parse_c3d(test::c3d_file(spec), "plate.c3d").plate_loads.empty());
  }
}

// A type-4 plate: its calibration matrix (row index fastest) maps the six channels to forces
// and moments, and the vertical load is the third row's. Here Fz = 2 Fz' - 0.5 Mx'.
TEST(C3dParser, Type4ForcePlatesApplyTheirCalibrationMatrix) {
  test::C3dSpec spec = two_markers();
  spec.analog_channels = 6;
  spec.analog_words = 6;
  spec.analog = {{0, 0, 0, 0, 0, 0}, {7, 3, -100, 40, 0, 0}};
  spec.plate_type = 4;
  spec.plate_channels = {1, 2, 3, 4, 5, 6};
  spec.plate_calibration.assign(36, 0.0);
  spec.plate_calibration[6 * 2 + 2] = 2.0;   // row 2 (Fz), column 2 (Fz')
  spec.plate_calibration[6 * 3 + 2] = -0.5;  // row 2, column 3 (Mx')
  spec.plate_calibration[6 * 2 + 0] = 9.0;   // row 0 (Fx), column 2: not vertical
  const C3dFile f = parse_c3d(test::c3d_file(spec), "plate.c3d");
  ASSERT_EQ(f.plate_loads.size(), 1u);
  EXPECT_EQ(f.plate_loads[0], (std::vector<double>{0.0, 220.0}));  // |2 (-100) - 0.5 (40)|
  // Without a calibration matrix (or with an empty one) the channels are the forces, as for
  // type 2.
  spec.plate_calibration.clear();
  EXPECT_EQ(parse_c3d(test::c3d_file(spec), "plate.c3d").plate_loads,
            (std::vector<std::vector<double>>{{0.0, 100.0}}));
}

TEST(C3dParser, LabelledEventsInMinutesAndSeconds) {
  test::C3dSpec spec;
  spec.labels = {"LHEE"};
  spec.frames = {{0, 0, 0}, {1, 0, 0}};
  spec.event_contexts = {"Left", "Right", "General"};
  spec.event_labels = {"Foot Strike", "Foot Off", "Event"};
  spec.event_times = {0.0, 1.25, 1.0, 2.5, 0.0, std::nan("")};
  C3dFile f = parse_c3d(test::c3d_file(spec), "events.c3d");
  ASSERT_EQ(f.events.size(), 2u);  // the third's time is no number
  EXPECT_EQ(f.events[0].context, "Left");
  EXPECT_EQ(f.events[0].label, "Foot Strike");
  EXPECT_EQ(f.events[0].time, 1.25);
  EXPECT_EQ(f.events[1].label, "Foot Off");
  EXPECT_EQ(f.events[1].time, 62.5);
  // EVENT:USED counts the events in use; a file without the group has none.
  spec.event_used = 1;
  EXPECT_EQ(parse_c3d(test::c3d_file(spec), "events.c3d").events.size(), 1u);
  spec.event_times.clear();
  EXPECT_TRUE(parse_c3d(test::c3d_file(spec), "events.c3d").events.empty());
}

TEST(C3dParser, MalformedFilesNameTheByteAndWhatWasExpected) {
  const std::string good = test::c3d_file(two_markers());
  const auto message = [](const std::string& bytes) {
    try {
      parse_c3d(bytes, "bad.c3d");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.c3d");
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("short"),
            "at byte 0: expected a 512-byte header, found the end of the file (5 bytes)");
  std::string no_key = good;
  no_key[1] = 0x51;
  EXPECT_NE(message(no_key).find("at byte 1: expected the C3D key 0x50"), std::string::npos);
  std::string bad_processor = good;
  bad_processor[512 + 3] = 90;
  EXPECT_NE(message(bad_processor).find("processor type"), std::string::npos);
  // Data cut short: the frames cannot fit, and nothing that large is allocated.
  std::string cut = good.substr(0, good.size() - 10);
  EXPECT_NE(message(cut).find("bytes of point and analog data"), std::string::npos);
  std::string many_frames = good;
  many_frames[8] = static_cast<char>(0xff);  // last frame 65 535
  many_frames[9] = static_cast<char>(0xff);
  EXPECT_NE(message(many_frames).find("65535 frames"), std::string::npos);
  std::string parameter_past_end = good.substr(0, 512 + 40);
  EXPECT_NE(message(parameter_past_end).find("expected"), std::string::npos);
  // A parameter name is any bytes: quoted printable (a name with a line break, found by
  // fuzzing, made the one-line error three lines).
  std::string bad_name = good;
  const std::size_t at = bad_name.find("LABELS");
  ASSERT_NE(at, std::string::npos);
  bad_name[at + 2] = '\n';
  bad_name[at + 6 + 2] = 3;  // the type, after the name and the offset of the next entry
  EXPECT_NE(message(bad_name).find("for 'LA?ELS', found 3"), std::string::npos)
      << message(bad_name);
}

// A rate of 0 in the header and POINT:RATE is an exporter's "unknown": refused, saying that
// --fps gives the rate, and read as written when the caller gives it; a negative rate never.
TEST(C3dParser, AZeroRateIsReadOnlyWhenTheRateIsGiven) {
  test::C3dSpec spec = two_markers();
  spec.rate = 0.0;
  const std::string zero = test::c3d_file(spec);
  try {
    parse_c3d(zero, "zero.c3d");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "at byte 20: expected a positive frame rate in the header or POINT:RATE (--fps "
              "gives the rate)");
  }
  const C3dFile read = parse_c3d(zero, "zero.c3d", true);
  EXPECT_EQ(read.rate, 0.0);
  EXPECT_EQ(read.frames, spec.frames.size());
  const std::vector<double> good = parse_c3d(test::c3d_file(two_markers()), "good.c3d").positions;
  ASSERT_EQ(read.positions.size(), good.size());
  EXPECT_EQ(std::memcmp(read.positions.data(), good.data(), good.size() * sizeof(double)), 0);
  spec.rate = -50.0;
  EXPECT_THROW(parse_c3d(test::c3d_file(spec), "negative.c3d", true), InputError);
}

// POINT:LABELS of dimensions 5 x 3 x 0 holds no bytes, so no labels: the points get the
// default names (it was read past the parameter's data, found by fuzzing).
TEST(C3dParser, ACharacterArrayWithAnEmptyDimensionHoldsNoStrings) {
  std::string bytes = test::c3d_file(two_markers());
  const std::size_t at = bytes.find("LABELS");
  ASSERT_NE(at, std::string::npos);
  const std::size_t type = at + 6 + 2;  // after the name and the offset of the next entry
  ASSERT_EQ(static_cast<signed char>(bytes[type]), -1);
  ASSERT_EQ(bytes[type + 1], 2);  // two dimensions, then the characters
  bytes[type + 1] = 3;
  bytes[type + 4] = 0;  // a third dimension of 0, where the first character was
  const C3dFile f = parse_c3d(bytes, "empty_labels.c3d");
  ASSERT_EQ(f.labels.size(), 3u);
  EXPECT_EQ(f.labels[0], "point1");
  EXPECT_EQ(f.labels[2], "point3");
}

// Truncated at every length and with bytes changed at random (a fixed seed), a file is read
// or refused with an InputError: never a crash, a hang or a read outside it (the sanitizer
// build runs this too).
TEST(C3dParser, DamagedFilesAreReadOrRefusedNeverCrash) {
  const std::string good = test::c3d_file(two_markers());
  std::size_t refused = 0;
  const auto attempt = [&](const std::string& bytes) {
    try {
      const C3dFile f = parse_c3d(bytes, "damaged.c3d");
      EXPECT_EQ(f.positions.size(), 3 * f.frames * f.points());
    } catch (const InputError&) {
      ++refused;
    }
  };
  for (std::size_t n = 0; n < good.size(); n += 7) {
    attempt(good.substr(0, n));
  }
  std::uint32_t state = 12345;
  const auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int k = 0; k < 3000; ++k) {
    std::string bytes = good;
    for (int flips = 1 + static_cast<int>(next() % 4); flips > 0; --flips) {
      bytes[next() % bytes.size()] = static_cast<char>(next() & 0xff);
    }
    attempt(bytes);
  }
  EXPECT_GT(refused, 0u);
}

TEST(C3dParser, MissingFileIsAnInputError) {
  EXPECT_THROW(read_c3d("/nonexistent/take.c3d"), InputError);
}

}  // namespace
}  // namespace stillpoint
