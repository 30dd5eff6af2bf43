#include "io/take_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "io/bvh_test_text.hpp"
#include "io/c3d_test_file.hpp"
#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

using test::small_bvh;
using test::TempFile;

TEST(TakeLoader, OneFile) {
  const TempFile f(small_bvh(), "walk.bvh");
  const Take take = load_take({f.path()}, {Unit::cm});
  EXPECT_EQ(take.frames, 2u);
  EXPECT_EQ(take.fps, 30.0);
  EXPECT_EQ(take.unit, Unit::cm);
  EXPECT_EQ(take.metres_per_unit, 0.01);
  EXPECT_FALSE(take.unit_guessed);
  ASSERT_EQ(take.objects.size(), 2u);
  EXPECT_EQ(take.objects[0].name, "Hips");
  EXPECT_EQ(take.objects[1].parent, 0u);
}

TEST(TakeLoader, SeveralFilesFormOneTakeAndClashingNamesTakeTheStem) {
  const TempFile left(small_bvh("WRIST"), "leftHand.bvh");
  const TempFile right(small_bvh("WRIST"), "rightHand.bvh");
  const TempFile ball(
      "HIERARCHY\nROOT ball\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " End Site\n {\n  OFFSET 0 0 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n"
      "0 0 0\n0 1 0\n",
      "ball.bvh");
  const Take take = load_take({left.path(), ball.path(), right.path()});
  ASSERT_EQ(take.objects.size(), 5u);
  EXPECT_EQ(take.files.size(), 3u);
  EXPECT_EQ(take.objects[0].name, "leftHand:WRIST");
  EXPECT_EQ(take.objects[1].name, "leftHand:Knee");
  EXPECT_EQ(take.objects[2].name, "ball");
  EXPECT_TRUE(take.objects[2].prop);
  EXPECT_FALSE(take.objects[0].prop);
  EXPECT_EQ(take.objects[3].name, "rightHand:WRIST");
  EXPECT_EQ(take.objects[4].parent, 3u);
  EXPECT_EQ(take.objects[4].file, 2u);
  EXPECT_TRUE(take.unit_guessed);
  EXPECT_FALSE(take.unit_reason.empty());
}

TEST(TakeLoader, AFolderIsTheTakeFilesInIt) {
  const TempFile hand(small_bvh("WRIST"), "hand.bvh");
  const std::string dir = std::filesystem::path(hand.path()).parent_path().string();
  std::ofstream(dir + "/ball.bvh")
      << "HIERARCHY\nROOT ball\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
         " End Site\n {\n  OFFSET 0 0 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n"
         "0 0 0\n0 1 0\n";
  std::ofstream(dir + "/notes.txt") << "not a take\n";
  std::filesystem::create_directories(dir + "/inner");
  std::ofstream(dir + "/inner/other.bvh") << "not read: folders are not searched\n";
  const Take take = load_take({dir});
  ASSERT_EQ(take.files.size(), 2u);
  EXPECT_EQ(take.files[0], dir + "/ball.bvh");  // sorted
  EXPECT_EQ(take.files[1], hand.path());
  ASSERT_EQ(take.objects.size(), 3u);
  EXPECT_TRUE(take.objects[0].prop);
  EXPECT_EQ(load_take({dir + "/inner/.."}).objects.size(), 3u);  // by another name
  std::filesystem::create_directories(dir + "/empty");
  try {
    load_take({dir + "/empty"});
    FAIL() << "a folder without take files loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty: is a folder without .bvh"), std::string::npos)
        << e.what();
  }
  // A file given twice, by another path or also through its folder, is refused: it would be
  // two copies of each of its objects.
  for (const std::vector<std::string>& twice :
       {std::vector<std::string>{hand.path(), dir + "/inner/../hand.bvh"},
        std::vector<std::string>{dir, hand.path()}}) {
    try {
      load_take(twice);
      FAIL() << "a file given twice loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected each take file once"), std::string::npos)
          << e.what();
    }
  }
}

TEST(TakeLoader, AnArticulatedObjectInItsOwnFileIsAPropBesideTheHands) {
  // A laptop: its base and its screen, hinged; alone in its file it is no skeleton's part.
  const std::string laptop_text =
      "HIERARCHY\nROOT base\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n JOINT screen\n {\n  OFFSET 0 0 -10\n  CHANNELS 1 "
      "Xrotation\n  End Site\n  {\n   OFFSET 0 20 0\n  }\n }\n}\nMOTION\nFrames: 2\n"
      "Frame Time: 0.0333333\n0 0 0 0 0 0 90\n0 0 0 0 0 0 100\n";
  // A hand: a wrist and a four-joint finger, more parts than any prop.
  std::string hand_text =
      "HIERARCHY\nROOT WRIST\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition "
      "Yposition Zposition\n";
  for (int k = 1; k <= 4; ++k) {
    hand_text +=
        " JOINT finger" + std::to_string(k) + "\n {\n OFFSET 0 2 0\n CHANNELS 1 " + "Xrotation\n";
  }
  hand_text += " End Site\n {\n OFFSET 0 1 0\n }\n";
  for (int k = 0; k <= 4; ++k) {
    hand_text += " }\n";
  }
  hand_text += "MOTION\nFrames: 2\nFrame Time: 0.0333333\n0 0 0 0 0 0 0\n0 0 0 5 5 5 5\n";
  const TempFile hand(hand_text, "hand.bvh");
  const TempFile laptop(laptop_text, "laptop.bvh");
  const Take alone = load_take({laptop.path()}, {Unit::cm});
  ASSERT_EQ(alone.objects.size(), 2u);
  EXPECT_FALSE(alone.objects[0].prop);  // a two-part hierarchy on its own: not a prop
  const Take take = load_take({hand.path(), laptop.path()}, {Unit::cm});
  ASSERT_EQ(take.objects.size(), 7u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_FALSE(take.objects[k].prop) << take.objects[k].name;
  }
  EXPECT_EQ(take.objects[5].name, "base");
  EXPECT_TRUE(take.objects[5].prop);
  EXPECT_TRUE(take.objects[6].prop);
  EXPECT_EQ(take.objects[6].parent, 5u);
}

// Ten frames of one heel marker moving along x, the file's frames numbered from
// `first_frame`: a trial to label events on.
test::C3dSpec heel_trial(int first_frame) {
  test::C3dSpec spec;
  spec.labels = {"LHEE"};
  for (int f = 0; f < 10; ++f) {
    spec.frames.push_back({static_cast<double>(f), 0, 0});
  }
  spec.first_frame = first_frame;
  return spec;
}

// A C3D file's event times count from the capture's frame 1; the file's own frames are
// numbered from its first frame (63 here): 0.66 s at 100 Hz is file frame 67, take frame 4.
TEST(TakeLoader, C3dEventsLandOnTheTakesFrames) {
  test::C3dSpec spec = heel_trial(63);
  spec.event_contexts = {"Left", "Right", "Left"};
  spec.event_labels = {"Foot Strike", "Foot Off", "Foot Off"};
  spec.event_times = {0.0, 0.66, 0.0, 0.62, 0.0, 0.80};
  const TempFile trial(test::c3d_file(spec), "trial.c3d");
  const Take take = load_take({trial.path()});
  ASSERT_EQ(take.labelled_events.size(), 3u);
  EXPECT_EQ(take.labelled_events[0].frame, 4u);
  EXPECT_EQ(take.labelled_events[0].label, "Foot Strike");
  EXPECT_EQ(take.labelled_events[1].frame, 0u);            // file frame 63
  EXPECT_EQ(take.labelled_events[2].frame, std::nullopt);  // file frame 81: after the take
  EXPECT_NEAR(take.labelled_events[0].time, 0.66, 1e-6);   // as the file gives it (float)
}

// A C3D file whose rate is 0 (unknown) is read with --fps, its events timed by that rate:
// 0.33 s at 50 fps is capture frame 18, take frame 4 from the file's first frame 14.
TEST(TakeLoader, C3dOfUnknownRateIsTimedByTheGivenRate) {
  test::C3dSpec spec = heel_trial(14);
  spec.rate = 0.0;
  spec.event_contexts = {"Left"};
  spec.event_labels = {"Foot Strike"};
  spec.event_times = {0.0, 0.33};
  const TempFile trial(test::c3d_file(spec), "unknown_rate.c3d");
  EXPECT_THROW(load_take({trial.path()}), InputError);
  LoadOptions options;
  options.fps = 50.0;
  const Take take = load_take({trial.path()}, options);
  EXPECT_EQ(take.frames, 10u);
  EXPECT_EQ(take.frame_time, 1.0 / 50.0);
  EXPECT_EQ(take.file_frame_time, 0.0);
  ASSERT_EQ(take.labelled_events.size(), 1u);
  EXPECT_EQ(take.labelled_events[0].frame, 4u);
}

TEST(TakeLoader, C3dTakesAreInTheirPointUnits) {
  test::C3dSpec spec;
  spec.labels = {"LHEE", "LTOE"};
  spec.frames = {{0, 0, 50, 150, 0, 40}, {1, 0, 50, 151, 0, 40}, {2, 0, 50, 152, 0, 40}};
  spec.rate = 200.0;
  spec.units = "mm";
  const TempFile walk(test::c3d_file(spec), "walk.c3d");
  const Take take = load_take({walk.path()});
  EXPECT_EQ(take.frames, 3u);
  EXPECT_EQ(take.fps, 200.0);
  EXPECT_EQ(take.unit, Unit::mm);
  EXPECT_FALSE(take.unit_guessed);
  ASSERT_EQ(take.objects.size(), 2u);
  EXPECT_FALSE(take.objects[0].prop);  // a marker on its own is no prop
  EXPECT_EQ(take.objects[1].world[2].translation.x(), 152.0);
  // A unit stillpoint does not know needs --unit; so does a file of model outputs only.
  spec.units = "furlong";
  const TempFile odd(test::c3d_file(spec), "odd.c3d");
  EXPECT_THROW(load_take({odd.path()}), InputError);
  EXPECT_EQ(load_take({odd.path()}, {Unit::m}).unit, Unit::m);
  spec.units = "mm";
  spec.angles = {"LHEE", "LTOE"};
  const TempFile outputs(test::c3d_file(spec), "outputs.c3d");
  try {
    load_take({outputs.path()});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("no markers"), std::string::npos) << e.what();
  }
}

// The bundled CMU take's first `frames` frames, as BVH text (CMU units).
std::string bundled_start(std::size_t frames) {
  std::ifstream in(test::bundled_take(), std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  const std::size_t motion = text.find("MOTION\n");
  std::size_t begin = text.find('\n', text.find("Frame Time:", motion)) + 1;  // frame 0
  std::size_t end = begin;
  for (std::size_t k = 0; k < frames; ++k) {
    end = text.find('\n', end) + 1;
  }
  return text.substr(0, motion) + "MOTION\nFrames: " + std::to_string(frames) +
         "\nFrame Time: 0.0083333\n" + text.substr(begin, end - begin);
}

std::string blender_file(const std::string& name) {
  return std::string(STILLPOINT_TEST_DATA) + "/blender/" + name;
}

// The largest distance (metres) over the frames between each object of `take` and the one
// named partner(its name), for every object that has one; their count in *joints.
double worst_joint_distance(const Take& take,
                            const std::function<std::string(const std::string&)>& partner,
                            std::size_t* joints) {
  double worst = 0.0;
  *joints = 0;
  for (const Object& o : take.objects) {
    const std::optional<std::size_t> k = find_object(take, partner(o.name));
    if (!k) {
      continue;
    }
    ++*joints;
    for (std::size_t f = 0; f < take.frames; ++f) {
      worst =
          std::max(worst, (take.objects[*k].world[f].translation - o.world[f].translation).norm() *
                              take.metres_per_unit);
    }
  }
  return worst;
}

// A BVH body in CMU units beside a glTF ball in metres: the BVH's own skeleton decides its
// unit, and it is converted to the glTF's (before, it was taken to be in metres: a body 23 m
// tall).
TEST(TakeLoader, ABvhBesideADeclaredUnitIsMeasuredAndConverted) {
  const TempFile body(bundled_start(240), "body.bvh");
  const std::string glb = blender_file("cmu_131_01_ball_blender.glb");
  const Take take = load_take({body.path(), glb});
  EXPECT_EQ(take.unit, Unit::m);
  EXPECT_TRUE(take.unit_guessed);
  EXPECT_NE(take.unit_reason.find("that is cmu"), std::string::npos) << take.unit_reason;
  EXPECT_NE(take.unit_reason.find("converted to m"), std::string::npos) << take.unit_reason;
  std::size_t joints = 0;
  // "body:Hips" against "cmu_131_01_ball_blender:Hips"...
  const auto in_glb = [](const std::string& name) {
    const std::string bvh = "body:";
    return name.rfind(bvh, 0) == 0 ? "cmu_131_01_ball_blender:" + name.substr(bvh.size())
                                   : std::string();
  };
  EXPECT_LE(worst_joint_distance(take, in_glb, &joints), 1e-5);
  EXPECT_EQ(joints, 31u);
  // A zone is converted with its poses: the hand's reaches its child joints in metres.
  const std::optional<std::size_t> hand = find_object(take, "body:RightWrist");
  ASSERT_TRUE(hand);
  for (const Eigen::Vector3d& p : take.objects[*hand].zone) {
    EXPECT_LE(p.norm(), 0.3);
  }
}

// bundled_start(frames) with every length times `k`: the OFFSETs and the root's positions
// (the first three values of a frame; its other joints have rotations only).
std::string scaled(const std::string& bvh, double k) {
  std::istringstream in(bvh);
  std::ostringstream out;
  out.precision(17);
  bool motion = false;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "OFFSET") {
      double x = 0, y = 0, z = 0;
      words >> x >> y >> z;
      out << "OFFSET " << k * x << " " << k * y << " " << k * z << "\n";
    } else if (motion && !first.empty() && first != "Frames:" && first != "Frame") {
      std::istringstream values(line);
      double v = 0;
      for (int i = 0; values >> v; ++i) {
        out << (i ? " " : "") << (i < 3 ? k * v : v);
      }
      out << "\n";
    } else {
      motion = motion || first == "MOTION";
      out << line << "\n";
    }
  }
  return out.str();
}

// A BVH body that is plausible in the declared unit keeps it, although the guess alone
// prefers another: a child's 0.9 m in centimetres beside Blender's FBX (centimetres) would
// be 2.3 m in inches, the guess's nearer fit to an adult.
TEST(TakeLoader, ABvhBodyPlausibleInTheDeclaredUnitKeepsIt) {
  const std::string child = scaled(bundled_start(240), 90.0 / 22.96);
  const TempFile body(child, "child.bvh");
  EXPECT_EQ(load_take({body.path()}).unit, Unit::in);  // alone: the guess
  const Take take = load_take({body.path(), blender_file("cmu_131_01_ball_blender.fbx")});
  EXPECT_EQ(take.unit, Unit::cm);
  EXPECT_FALSE(take.unit_guessed);
  const std::optional<std::size_t> hips = find_object(take, "child:Hips");
  ASSERT_TRUE(hips);
  const Take alone = load_take({body.path()}, {Unit::cm});
  EXPECT_EQ(take.objects[*hips].world[100].translation, alone.objects[0].world[100].translation);
}

// A BVH file with a prop alone has no skeleton to measure: it is taken to be in the unit the
// other files declare.
TEST(TakeLoader, ABvhPropBesideADeclaredUnitIsInThatUnit) {
  std::string mug =
      "HIERARCHY\nROOT Mug\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 0.1 0\n }\n}\nMOTION\n"
      "Frames: 240\nFrame Time: 0.0083333\n";
  for (int f = 0; f < 240; ++f) {
    mug += "0.5 0.75 -1.5 0 0 0\n";
  }
  const TempFile file(mug, "mug.bvh");
  const Take take = load_take({file.path(), blender_file("cmu_131_01_ball_blender.glb")});
  EXPECT_EQ(take.unit, Unit::m);
  EXPECT_FALSE(take.unit_guessed);
  EXPECT_NE(take.unit_reason.find("hold no skeleton to measure"), std::string::npos)
      << take.unit_reason;
  const std::optional<std::size_t> k = find_object(take, "Mug");
  ASSERT_TRUE(k);
  EXPECT_EQ(take.objects[*k].world[100].translation, Eigen::Vector3d(0.5, 0.75, -1.5));
}

// Files that declare different units (Blender's FBX in centimetres, its glTF in metres) are
// one take in the first one's unit, the others converted.
TEST(TakeLoader, FilesDeclaringOtherUnitsAreConverted) {
  const std::string fbx = blender_file("cmu_131_01_ball_blender.fbx");
  const std::string glb = blender_file("cmu_131_01_ball_blender.glb");
  const Take take = load_take({fbx, glb});
  EXPECT_EQ(take.unit, Unit::cm);
  EXPECT_FALSE(take.unit_guessed);
  EXPECT_NE(take.unit_reason.find("declares m, converted to cm"), std::string::npos)
      << take.unit_reason;
  // Both files have the same stem: the second's names end in "#2".
  std::size_t joints = 0;
  const double worst = worst_joint_distance(
      take, [](const std::string& name) { return name + "#2"; }, &joints);
  EXPECT_EQ(joints, 32u);  // and the ball
  EXPECT_LE(worst, 1e-5);
}

TEST(TakeLoader, FilesThatDoNotShareAClockAreRejected) {
  const TempFile a(small_bvh(), "a.bvh");
  std::string fewer = small_bvh();
  fewer.replace(fewer.find("Frames: 2"), 9, "Frames: 1");
  fewer.erase(fewer.rfind("1 20"));
  const TempFile b(fewer, "b.bvh");
  std::string slower = small_bvh();
  slower.replace(slower.find("0.0333333"), 9, "0.0166667");
  const TempFile c(slower, "c.bvh");
  for (const std::string& other : {b.path(), c.path()}) {
    try {
      load_take({a.path(), other});
      ADD_FAILURE();
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), other);
      EXPECT_NE(e.message().find("share frame time, and frame count to within 1 %"),
                std::string::npos)
          << e.what();
    }
  }
}

// A rate given in place of the files' own (LoadOptions::fps): every file is timed anew, so
// files that state other rates are one take; the take keeps the first file's own frame time.
TEST(TakeLoader, AGivenRateTimesEveryFileAnew) {
  const TempFile a(small_bvh(), "a.bvh");  // 0.0333333 s per frame
  std::string faster = small_bvh();
  faster.replace(faster.find("0.0333333"), 9, "0.0166667");
  const TempFile b(faster, "b.bvh");
  LoadOptions options;
  options.unit = Unit::cm;
  options.fps = 24.0;
  const Take take = load_take({a.path(), b.path()}, options);
  EXPECT_EQ(take.fps, 24.0);
  EXPECT_EQ(take.frame_time, 1.0 / 24.0);
  EXPECT_EQ(take.file_frame_time, 0.0333333);
  EXPECT_EQ(take.objects.size(), 4u);
  EXPECT_FALSE(load_take({a.path()}, {Unit::cm}).file_frame_time);
  EXPECT_THROW(load_take({a.path(), b.path()}, {Unit::cm}), InputError);
  // A Frame Time of 0 (an exporter's "unknown") is a rate only the caller can give.
  std::string unknown = small_bvh();
  unknown.replace(unknown.find("0.0333333"), 9, "0");
  const TempFile c(unknown, "c.bvh");
  EXPECT_THROW(load_take({c.path()}, {Unit::cm}), InputError);
  const Take timed = load_take({c.path()}, options);
  EXPECT_EQ(timed.fps, 24.0);
  EXPECT_EQ(timed.file_frame_time, 0.0);
}

TEST(TakeLoader, FilesAFewFramesApartAreCutToTheirCommonFrames) {
  EXPECT_TRUE(same_take_length(4000, 4000));
  EXPECT_TRUE(same_take_length(4000, 3960));
  EXPECT_FALSE(same_take_length(4000, 3959));
  EXPECT_TRUE(same_take_length(99, 100));
  EXPECT_FALSE(same_take_length(98, 99));  // 1 % of 99 is no whole frame
  EXPECT_FALSE(same_take_length(2, 1));
  EXPECT_FALSE(same_take_length(0, 1));
  EXPECT_TRUE(same_take_length(0, 0));
  const TempFile hand(test::chain_bvh("WRIST", 4, 200), "leftHand.bvh");
  const TempFile mug(test::chain_bvh("mug1", 1, 199), "mug1.bvh");
  const TempFile other(test::chain_bvh("WRIST", 4, 201), "rightHand.bvh");
  const Take take = load_take({hand.path(), mug.path(), other.path()}, {Unit::cm});
  EXPECT_EQ(take.frames, 199u);
  EXPECT_EQ(take.file_frames, (std::vector<std::size_t>{200, 199, 201}));
  EXPECT_TRUE(take.files_cut());
  for (const Object& o : take.objects) {
    ASSERT_EQ(o.world.size(), 199u) << o.name;
    // The first frames, not resampled: frame f has the root at x = f.
    EXPECT_EQ(o.world.back().translation.x(), 198.0) << o.name;
  }
  const Take same = load_take({hand.path()}, {Unit::cm});
  EXPECT_FALSE(same.files_cut());
  EXPECT_EQ(same.file_frames, (std::vector<std::size_t>{200}));
  // Three frames apart is more than 1 % of 201: the file that widens the spread is named,
  // with the counts that would do.
  const TempFile short_hand(test::chain_bvh("WRIST", 4, 198), "short.bvh");
  try {
    load_take({other.path(), hand.path(), short_hand.path()}, {Unit::cm});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), short_hand.path());
    EXPECT_NE(e.message().find("has 198 frames at 0.008333 s per frame, expected 199 to 202 "
                               "frames at 0.008333 s per frame like the take's other files"),
              std::string::npos)
        << e.what();
  }
}

TEST(TakeLoader, FrameTimesWrittenWithDifferentPrecisionAreOneClock) {
  // ManipNet writes 0.008333334, CMU conversions 0.0083333: both 120 fps.
  std::string a_text = small_bvh();
  a_text.replace(a_text.find("0.0333333"), 9, "0.0083333");
  std::string b_text = small_bvh("WRIST");
  b_text.replace(b_text.find("0.0333333"), 9, "0.008333334");
  const TempFile a(a_text, "body.bvh");
  const TempFile b(b_text, "hand.bvh");
  const Take take = load_take({a.path(), b.path()}, {Unit::cm});
  EXPECT_EQ(take.fps, 120.0);
  EXPECT_EQ(take.objects.size(), 4u);
  // 120 against 119.5 fps is not rounding.
  std::string c_text = small_bvh("WRIST");
  c_text.replace(c_text.find("0.0333333"), 9, "0.0083682");
  const TempFile c(c_text, "other.bvh");
  EXPECT_THROW(load_take({a.path(), c.path()}, {Unit::cm}), InputError);
}

// Whatever the format, a frame time outside a microsecond to an hour is an error naming the
// file (BVH names the line too: bvh_parser_test.cpp).
TEST(TakeLoader, FrameTimesOutsideTheRangeAreRejected) {
  test::C3dSpec spec;
  spec.labels = {"LHEE"};
  spec.frames = {{0, 0, 50}, {1, 0, 50}};
  spec.units = "mm";
  spec.rate = 1e-4;  // 10 000 s per frame
  const TempFile slow(test::c3d_file(spec), "slow.c3d");
  try {
    load_take({slow.path()});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), slow.path());
    EXPECT_NE(e.message().find("10000 s per frame, expected 1e-06 to 3600 s per frame"),
              std::string::npos)
        << e.what();
  }
  spec.rate = 1.0 / 3600.0;
  const TempFile hourly(test::c3d_file(spec), "hourly.c3d");
  EXPECT_EQ(load_take({hourly.path()}).frames, 2u);
}

TEST(TakeLoader, UnsupportedExtension) {
  const TempFile a(small_bvh(), "a.txt");
  EXPECT_THROW(load_take({a.path()}), InputError);
}

TEST(TakeLoader, TakeFilesAreKnownByTheirExtensionInAnyCase) {
  for (const std::string_view ext : kTakeExtensions) {
    std::string upper(ext);
    for (char& ch : upper) {
      ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    EXPECT_TRUE(is_take_file("dir/take" + std::string(ext))) << ext;
    EXPECT_TRUE(is_take_file("dir/take" + upper)) << upper;
    EXPECT_NE(take_file_types().find(std::string(ext)), std::string::npos) << ext;
  }
  EXPECT_FALSE(is_take_file("take.obj"));
  EXPECT_FALSE(is_take_file("take.bvh.txt"));
  EXPECT_FALSE(is_take_file("bvh"));
  EXPECT_EQ(take_file_types().substr(0, 6), ".bvh, ");
  EXPECT_EQ(take_file_types().substr(take_file_types().size() - 9), " or .gltf");
}

}  // namespace
}  // namespace stillpoint
