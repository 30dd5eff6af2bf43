#include "cli/run.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/bvh_test_text.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

struct Result {
  int code;
  std::string out;
  std::string err;
};

Result run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "stillpoint");
  std::vector<const char*> argv;
  for (const auto& a : args) {
    argv.push_back(a.c_str());
  }
  std::ostringstream out;
  std::ostringstream err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

TEST(Cli, InfoJson) {
  const Result r = run_cli({"info", "--format", "json", test::bundled_take()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 994);
  EXPECT_EQ(j["fps"], 120.0);
  EXPECT_EQ(j["unit"], "cmu");
  EXPECT_NEAR(j["metres_per_unit"].get<double>(), 0.0254 / 0.45, 1e-12);
  ASSERT_EQ(j["objects"].size(), 31u);
  EXPECT_EQ(j["objects"][0]["name"], "Hips");
  EXPECT_TRUE(j["objects"][0]["parent"].is_null());
  EXPECT_EQ(j["objects"][1]["parent"], "Hips");
  EXPECT_EQ(j["feet"], nlohmann::json::parse(R"([{"foot": "LeftAnkle", "parts": ["LeftAnkle",
      "LeftToe"]}, {"foot": "RightAnkle", "parts": ["RightAnkle", "RightToe"]}])"));
}

TEST(Cli, InfoTextAndGivenUnit) {
  const Result r = run_cli({"info", "--unit", "in", test::bundled_take()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("frames:   994"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unit:     in (0.0254 m per unit; given with --unit)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    LHipJoint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("feet:     2 (the footprints' feet; --objects feet examines their "
                       "parts)\n  LeftAnkle: LeftAnkle, LeftToe\n  RightAnkle: RightAnkle, "
                       "RightToe\n"),
            std::string::npos)
      << r.out;
}

TEST(Cli, HelpForEveryCommand) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"info", "--help"}, {"detect", "--help"}}) {
    const Result r = run_cli(args);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  EXPECT_NE(run_cli({"info", "--help"}).out.find("Examples"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(run_cli({}).code, kExitUsage);
  EXPECT_EQ(run_cli({"info"}).code, kExitUsage);
  EXPECT_EQ(run_cli({"info", "--unit", "furlong", test::bundled_take()}).code, kExitUsage);
  EXPECT_EQ(run_cli({"frobnicate"}).code, kExitUsage);
}

TEST(Cli, BadInputIsOneLineNamingFileAndLine) {
  std::string text = test::small_bvh();
  text.replace(text.find("1 20 0 0"), 8, "1 20 x 0");
  const test::TempFile bad(text, "bad.bvh");
  const Result r = run_cli({"info", bad.path()});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_EQ(r.err, "stillpoint: error: " + bad.path() +
                       ":20: expected a finite number for channel 3 of 9, found 'x'\n");
  EXPECT_TRUE(r.out.empty());
}

// A small file of 1 500 one-joint ROOTs (each a prop) would ask for over a million pairs:
// one error line and exit 1, not gigabytes.
TEST(Cli, TooManyPairsIsOneErrorLine) {
  std::string text = "HIERARCHY\n";
  std::string frame;
  for (int i = 0; i < 1500; ++i) {
    text += "ROOT r" + std::to_string(i) +
            "\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n End Site\n {\n"
            "  OFFSET 0 1 0\n }\n}\n";
    frame += (i ? " " : "") + std::to_string(i) + " 0 0";
  }
  text += "MOTION\nFrames: 2\nFrame Time: 0.01\n" + frame + "\n" + frame + "\n";
  const test::TempFile roots(text, "roots.bvh");
  const Result r = run_cli({"detect", roots.path()});
  EXPECT_EQ(r.code, kExitInputError);
  EXPECT_EQ(r.err, "stillpoint: error: " + roots.path() +
                       ": its 1500 objects (1500 of them props) make more than 1000000 object "
                       "pairs, expected at most that many; choose some with --objects or "
                       "--references\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(run_cli({"detect", "--objects", "r0", roots.path()}).code, 0);
}

// A list option takes one value each time (comma-separated, or the option repeated): the
// files after it stay the take's, however many.
TEST(Cli, ListOptionsLeaveTheFilesToTheTake) {
  const test::TempFile a(test::small_bvh("Hips"), "a.bvh");
  const test::TempFile b(test::small_bvh("Pelvis"), "b.bvh");
  const auto pairs = [](const Result& r) {
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? nlohmann::json::parse(r.out)["summary"]["pairs"].get<int>() : -1;
  };
  EXPECT_EQ(pairs(run_cli({"detect", "--format", "json", "--objects", "Hips", a.path(), b.path()})),
            1);
  EXPECT_EQ(pairs(run_cli({"detect", "--objects", "Hips", "--objects", "Pelvis", "--references",
                           "world", "--zone", "Hips=0.2", "--zone", "Pelvis=0.3", "--format",
                           "json", a.path(), b.path()})),
            2);
  EXPECT_EQ(pairs(run_cli({"detect", "--format", "json", "--objects", "Hips,Pelvis", "--references",
                           "all", a.path(), b.path()})),
            2 + 2 * 3 - 1);
}

TEST(Cli, DetectJsonHasTheSchemaFields) {
  const Result r = run_cli({"detect", "--format", "json", test::bundled_take()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "stillpoint/1");
  for (const char* k : {"files", "frames", "fps", "unit", "metres_per_unit"}) {
    EXPECT_TRUE(j["take"].contains(k)) << k;
  }
  for (const char* k : {"speed_tolerance", "drift_tolerance", "min_duration", "zone_radius"}) {
    EXPECT_TRUE(j["parameters"].contains(k)) << k;
  }
  ASSERT_FALSE(j["constraints"].empty());
  for (const auto& c : j["constraints"]) {
    for (const char* k :
         {"object", "reference", "kind", "start", "end", "point", "local_point", "max_drift"}) {
      ASSERT_TRUE(c.contains(k)) << k;
    }
    EXPECT_LE(c["start"].get<int>(), c["end"].get<int>());
    EXPECT_GE(c["max_drift"].get<double>(), 0.0);
    EXPECT_EQ(c.contains("direction"), c["kind"] == "line");
    EXPECT_EQ(c.contains("local_direction"), c["kind"] == "line");
  }
  EXPECT_EQ(j["summary"]["constraints"], j["constraints"].size());
  // Same bytes on a second run.
  EXPECT_EQ(run_cli({"detect", "--format", "json", test::bundled_take()}).out, r.out);
}

TEST(Cli, CsvHoldsTheSameConstraintsAsJson) {
  const auto j =
      nlohmann::json::parse(run_cli({"detect", "--format", "json", test::bundled_take()}).out);
  const Result csv = run_cli({"detect", "--format", "csv", test::bundled_take()});
  ASSERT_EQ(csv.code, 0);
  std::istringstream in(csv.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("object,reference,kind,start,end,", 0), 0u) << line;
  std::size_t row = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(row, j["constraints"].size());
    const auto& c = j["constraints"][row++];
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      f.push_back(cell);
    }
    ASSERT_GE(f.size(), 20u) << line;
    EXPECT_EQ(f[0], c["object"]);
    EXPECT_EQ(f[1], c["reference"]);
    EXPECT_EQ(f[2], c["kind"]);
    EXPECT_EQ(std::stoul(f[3]), c["start"].get<std::size_t>());
    EXPECT_EQ(std::stoul(f[4]), c["end"].get<std::size_t>());
    EXPECT_NEAR(std::stod(f[8]), c["point"][0].get<double>(), 1e-12);
  }
  EXPECT_EQ(row, j["constraints"].size());
}

// --format events: a strike where a run of the foot's world constraints begins and an off
// where it ends, but at the take's ends; the runs taken here from the JSON report.
TEST(Cli, EventsBoundTheRunsOfTheFeetsWorldConstraints) {
  const auto j =
      nlohmann::json::parse(run_cli({"detect", "--format", "json", test::bundled_take()}).out);
  const std::size_t frames = j["take"]["frames"];
  std::vector<std::string> want;
  for (const std::string foot : {"LeftAnkle", "RightAnkle"}) {
    const std::string toe = foot.substr(0, foot.size() - 5) + "Toe";
    std::vector<char> covered(frames, 0);
    for (const auto& c : j["constraints"]) {
      if (c["reference"] == "world" && (c["object"] == foot || c["object"] == toe)) {
        for (std::size_t f = c["start"]; f <= c["end"].get<std::size_t>(); ++f) {
          covered[f] = 1;
        }
      }
    }
    for (std::size_t f = 1; f + 1 < frames; ++f) {
      if (covered[f] && !covered[f - 1]) {
        want.push_back(foot + ",strike," + std::to_string(f));
      }
      if (covered[f] && !covered[f + 1]) {
        want.push_back(foot + ",off," + std::to_string(f));
      }
    }
  }
  const Result r = run_cli({"detect", "--format", "events", test::bundled_take()});
  ASSERT_EQ(r.code, 0);
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "foot,event,frame,file_frame,time");
  std::vector<std::string> got;
  std::size_t previous = 0;
  while (std::getline(in, line)) {
    const std::size_t third = line.find(',', line.find(',', line.find(',') + 1) + 1);
    got.push_back(line.substr(0, third));
    const std::size_t frame = std::stoul(line.substr(line.find(',', line.find(',') + 1) + 1));
    EXPECT_GE(frame, previous) << line;  // in frame order
    previous = frame;
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  EXPECT_GE(got.size(), 20u);  // about 15 steps
}

TEST(Cli, TextReportFitsIn100Columns) {
  const auto fits = [](const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::size_t lines = 0;
    while (std::getline(in, line)) {
      EXPECT_LE(line.size(), 100u) << line;
      ++lines;
    }
    return lines;
  };
  const Result r = run_cli({"detect", test::bundled_take()});
  ASSERT_EQ(r.code, 0);
  EXPECT_GT(fits(r.out), 20u);
  EXPECT_NE(r.out.find("footprints LeftAnkle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary "), std::string::npos);
  EXPECT_NE(r.out.find(", objects all\n"), std::string::npos) << r.out;
  // The objects examined by name, while they fit; else how many.
  const Result few = run_cli({"detect", "--objects", "feet,Head", test::bundled_take()});
  ASSERT_EQ(few.code, 0) << few.err;
  fits(few.out);
  EXPECT_NE(few.out.find(", objects LeftAnkle,LeftToe,RightAnkle,RightToe,Head\n"),
            std::string::npos)
      << few.out;
  const Result many = run_cli({"detect", "--objects",
                               "Hips,LHipJoint,LeftHip,LeftKnee,LeftAnkle,LeftToe,RHipJoint,"
                               "RightHip,RightKnee,RightAnkle,RightToe,lowerback,Chest",
                               test::bundled_take()});
  ASSERT_EQ(many.code, 0) << many.err;
  fits(many.out);
  EXPECT_NE(many.out.find(", objects 13 of 31\n"), std::string::npos) << many.out;
}

// `--objects feet` is the rig's foot segments, as the footprints find them, in take order:
// the same constraints as those names given; and their constraints against the world are those of a
// run over every segment.
TEST(Cli, ObjectsFeetAreTheFootSegmentsOfTheRig) {
  const Result feet =
      run_cli({"detect", "--format", "json", "--objects", "feet", test::bundled_take()});
  ASSERT_EQ(feet.code, 0) << feet.err;
  const Result named = run_cli({"detect", "--format", "json", "--objects",
                                "RightToe,LeftAnkle,RightAnkle,LeftToe", test::bundled_take()});
  ASSERT_EQ(named.code, 0) << named.err;
  const auto j = nlohmann::json::parse(feet.out);
  EXPECT_EQ(j["parameters"]["objects"],
            nlohmann::json({"LeftAnkle", "LeftToe", "RightAnkle", "RightToe"}));
  EXPECT_EQ(j["summary"]["pairs"], 4);
  EXPECT_EQ(nlohmann::json::parse(named.out)["constraints"], j["constraints"]);

  const Result every = run_cli({"detect", "--format", "json", test::bundled_take()});
  ASSERT_EQ(every.code, 0) << every.err;
  const auto all = nlohmann::json::parse(every.out);
  nlohmann::json of_feet = nlohmann::json::array();
  for (const auto& c : all["constraints"]) {
    const std::string o = c["object"];
    if (c["reference"] == "world" &&
        (o.find("Ankle") != std::string::npos || o.find("Toe") != std::string::npos)) {
      of_feet.push_back(c);
    }
  }
  ASSERT_FALSE(of_feet.empty());
  EXPECT_EQ(of_feet, j["constraints"]);
  EXPECT_EQ(all["summary"]["feet"], j["summary"]["feet"]);

  // With other names: the feet and them, in take order.
  const Result more =
      run_cli({"detect", "--format", "json", "--objects", "feet,Head", test::bundled_take()});
  ASSERT_EQ(more.code, 0) << more.err;
  EXPECT_EQ(nlohmann::json::parse(more.out)["parameters"]["objects"],
            nlohmann::json({"LeftAnkle", "LeftToe", "RightAnkle", "RightToe", "Head"}));

  // A take without feet: one line, a usage error as an unknown name is.
  const test::TempFile arm(test::small_bvh("Shoulder"), "arm.bvh");
  const Result none = run_cli({"detect", "--objects", "feet", arm.path()});
  EXPECT_EQ(none.code, kExitUsage);
  EXPECT_EQ(none.err,
            "stillpoint: error: --objects feet: the take has no foot (no segment named with foot "
            "or ankle, no heel or toe markers such as LHEE and LTOE)\n");
}

// On real takes of other rigs and formats, `--objects feet` gives the feet's constraints of a
// run over every object, and the same footprints.
TEST(Cli, ObjectsFeetOfRealTakesGiveTheFullRunsFeet) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  for (const char* file :
       {"bandai1_walk_normal_001.bvh", "games105_walk_and_turn_left.bvh",
        "cmuiclone_002_03_run_jog.bvh", "c3dorg_pyCGM2_CGM24_Walking01_events.c3d",
        "humoto_carry_side_table_with_both_hands_walk_around-536.glb"}) {
    const std::string path = dir + "/" + file;
    const Result feet = run_cli({"detect", "--format", "json", "--objects", "feet", path});
    const Result every = run_cli({"detect", "--format", "json", path});
    ASSERT_EQ(feet.code, 0) << feet.err;
    ASSERT_EQ(every.code, 0) << every.err;
    const auto j = nlohmann::json::parse(feet.out);
    const auto all = nlohmann::json::parse(every.out);
    const auto& names = j["parameters"]["objects"];
    ASSERT_FALSE(names.empty()) << file;
    nlohmann::json expected = nlohmann::json::array();
    for (const auto& c : all["constraints"]) {
      if (std::find(names.begin(), names.end(), c["object"]) != names.end()) {
        expected.push_back(c);
      }
    }
    EXPECT_FALSE(expected.empty()) << file;
    EXPECT_EQ(j["constraints"], expected) << file;
    EXPECT_EQ(j["summary"]["feet"], all["summary"]["feet"]) << file;
  }
}

TEST(Cli, OutputFile) {
  const test::TempFile placeholder("", "unused");
  const std::string out_path = placeholder.path() + ".json";
  const Result r = run_cli({"info", "--format", "json", "-o", out_path, test::bundled_take()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::ifstream in(out_path);
  EXPECT_EQ(nlohmann::json::parse(in)["frames"], 994);
}

}  // namespace
}  // namespace stillpoint
