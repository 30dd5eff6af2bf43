#include "io/detection_writer.hpp"

#include "io/constraint_csv_writer.hpp"
#include "io/html_report_writer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace stillpoint {
namespace {

// Two markers on ten frames: the hand interpolated on frames 2 and 3, the box on frame 7.
Take markers() {
  Take take;
  take.files = {"markers.c3d"};
  take.frames = 10;
  take.frame_time = 0.01;
  take.fps = 100.0;
  take.unit = Unit::mm;
  take.metres_per_unit = 0.001;
  for (const char* name : {"hand", "box"}) {
    Object o;
    o.name = name;
    o.world.resize(take.frames);
    take.objects.push_back(o);
  }
  take.objects[0].filled = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0};
  take.objects[1].filled = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0};
  take.objects[1].prop = true;
  return take;
}

using test::constraint;

// Names are bytes from the files: a label that is not UTF-8 (a corrupt C3D, a Latin-1 file
// name) becomes U+FFFD in the JSON instead of failing the report.
TEST(DetectionWriter, JsonOfNamesThatAreNotUtf8) {
  Take take = markers();
  take.objects[0].name = "h\xe9nd\xff";
  take.files = {"caf\xe9.c3d"};
  const std::vector<Constraint> constraints = {constraint(0, 1, 1, 8)};
  std::ostringstream out;
  write_detection_json(out, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["constraints"][0]["object"], "h\xef\xbf\xbdnd\xef\xbf\xbd");
  EXPECT_EQ(j["take"]["files"][0], "caf\xef\xbf\xbd.c3d");
}

// A file cut to the take's frames (load_take) is named in every report, with its own count;
// the JSON key is there only then.
TEST(DetectionWriter, ReportsSayWhichFilesWereCutToTheTakesFrames) {
  Take take = markers();
  take.files = {"hand.bvh", "box.bvh"};
  take.file_frames = {11, 10};
  const std::vector<Constraint> constraints = {constraint(0, 1, 1, 8)};
  const DetectionCounts counts{3, 0, {}};
  std::ostringstream json, text, html;
  write_detection_json(json, take, DetectionSettings{}, constraints, counts);
  write_detection_text(text, take, DetectionSettings{}, constraints, counts);
  write_html_report(html, take, DetectionSettings{}, constraints, counts);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_EQ(j["take"]["file_frames"], (std::vector<std::size_t>{11, 10}));
  const std::string note = "hand.bvh (11 frames, its first 10 read)";
  EXPECT_NE(text.str().find(note), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("box.bvh ("), std::string::npos);
  EXPECT_NE(html.str().find(note), std::string::npos);
  take.file_frames = {10, 10};
  std::ostringstream uncut;
  write_detection_json(uncut, take, DetectionSettings{}, constraints, counts);
  EXPECT_FALSE(nlohmann::json::parse(uncut.str())["take"].contains("file_frames"));
}

// Every report says which objects were examined against which references.
TEST(DetectionWriter, ReportsNameTheObjectsAndReferencesExamined) {
  const Take take = markers();
  DetectionSettings settings;
  settings.references = {"world", take.objects[1].name};
  settings.objects = {take.objects[0].name};
  settings.zone_radii = {{take.objects[0].name, 0.2}};
  const std::vector<Constraint> constraints = {constraint(0, 1, 1, 8)};
  const DetectionCounts counts{1, 0, {}};
  std::ostringstream json, text, html;
  write_detection_json(json, take, settings, constraints, counts);
  write_detection_text(text, take, settings, constraints, counts);
  write_html_report(html, take, settings, constraints, counts);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_EQ(j["parameters"]["objects"], nlohmann::json({take.objects[0].name}));
  const std::string refs = "world," + take.objects[1].name;
  EXPECT_NE(text.str().find("references " + refs + ", objects " + take.objects[0].name + "\n"),
            std::string::npos)
      << text.str();
  EXPECT_NE(
      html.str().find("<tr><th>references</th><td>world, " + take.objects[1].name + "</td></tr>"),
      std::string::npos);
  EXPECT_NE(html.str().find("<tr><th>objects</th><td>" + take.objects[0].name + "</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.str().find("<tr><th>zone radius of " + take.objects[0].name + "</th><td>0.2 m"),
            std::string::npos);
  std::ostringstream defaults;
  write_html_report(defaults, take, DetectionSettings{}, constraints, counts);
  EXPECT_NE(defaults.str().find("<tr><th>references</th><td>world and props</td></tr>"),
            std::string::npos);
  EXPECT_NE(defaults.str().find("<tr><th>objects</th><td>all</td></tr>"), std::string::npos);
}

// summary.feet: the text report's footprints, with each one's first and last frame.
TEST(DetectionWriter, JsonSummaryListsTheFootprintsOfEachFoot) {
  Take take = markers();
  take.objects[0].name = "LeftFoot";
  take.objects[1].name = "LeftToe";
  take.objects[1].prop = false;
  take.objects[1].parent = 0;
  const std::vector<Constraint> constraints = {
      constraint(0, std::nullopt, 0, 2), constraint(1, std::nullopt, 2, 4),
      constraint(1, std::nullopt, 7, 8), constraint(1, 0, 0, 9)};  // not the world
  std::ostringstream json, text;
  write_detection_json(json, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  const nlohmann::json feet = nlohmann::json::parse(json.str())["summary"]["feet"];
  ASSERT_EQ(feet.size(), 1u);
  EXPECT_EQ(feet[0]["foot"], "LeftFoot");
  EXPECT_EQ(feet[0]["footprints"], 2);
  EXPECT_EQ(feet[0]["frames"], 7);
  EXPECT_EQ(feet[0]["prints"], nlohmann::json::parse("[[0, 4], [7, 8]]"));
  EXPECT_NE(text.str().find("footprints LeftFoot"), std::string::npos);
  EXPECT_NE(text.str().find("2 (7 frames, 70.0 % of the take)"), std::string::npos) << text.str();
}

// A force plate's loading beside the footprint over it: in the JSON per loading, in the text
// a line each, in the HTML's summary and on the foot's chart; a take without plates says
// nothing of them.
TEST(DetectionWriter, ReportsSetThePlateLoadingsBesideTheFootprints) {
  Take take = markers();
  take.objects[0].name = "LFOOT";
  take.objects[1].prop = false;
  const std::vector<Constraint> constraints = {constraint(0, std::nullopt, 3, 6)};
  std::ostringstream plain;
  write_detection_json(plain, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_FALSE(nlohmann::json::parse(plain.str())["summary"].contains("force_plates"));
  ForcePlate plate;
  plate.number = 2;
  plate.load = {0, 0, 0, 0, 300, 400, 400, 400, 0, 0};  // N: loaded on 4-7
  take.force_plates = {plate};
  std::ostringstream json, text, html;
  write_detection_json(json, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_html_report(html, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  const nlohmann::json p = nlohmann::json::parse(json.str())["summary"]["force_plates"];
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0]["file"], "markers.c3d");
  EXPECT_EQ(p[0]["number"], 2);
  EXPECT_EQ(p[0]["threshold"], 20.0);
  EXPECT_EQ(p[0]["loaded"], nlohmann::json::parse("[4, 7]"));
  EXPECT_EQ(p[0]["foot"], "LFOOT");
  EXPECT_EQ(p[0]["footprint"], nlohmann::json::parse("[3, 6]"));
  EXPECT_EQ(p[0]["onset_error_frames"], -1);
  EXPECT_EQ(p[0]["offset_error_frames"], -1);
  EXPECT_NE(text.str().find("\nplates     plate 2 loaded 4-7: LFOOT footprint 3-6 (onset -10 ms, "
                            "offset -10 ms)\n"),
            std::string::npos)
      << text.str();
  EXPECT_NE(html.str().find("<th>force plates</th><td id=\"plates\">plate 2 loaded 4-7: LFOOT "
                            "footprint 3-6"),
            std::string::npos);
  // and on the foot's chart, a strip over the loaded frames
  EXPECT_NE(html.str().find("<rect class=\"plate\""), std::string::npos);
  EXPECT_EQ(plain.str().find("plate"), std::string::npos);
}

// Sweeps both ways are a setting of every report: the JSON's parameters, a line of the text
// header, a row of the HTML settings; forward only, the text and HTML say nothing.
// The settings that are off by default, each said in the JSON's parameters, a line of the
// text's header and a row of the HTML settings when on.
TEST(DetectionWriter, ReportsSayWhenTheSweepsRanBothWaysOrSplitAtGaps) {
  struct Flag {
    bool DetectionSettings::*setting;
    const char* key;
    const char* text;
    const char* html;
  };
  const Flag flags[] = {
      {&DetectionSettings::both_directions, "both_directions",
       "          swept forward and backward in time\n",
       "<tr><th>sweeps</th><td>forward and backward in time</td></tr>"},
      {&DetectionSettings::split_at_gaps, "split_at_gaps",
       "          split at gaps: constraints on measured frames only\n",
       "<tr><th>gaps</th><td>split at: constraints on measured frames only</td></tr>"}};
  const Take take = markers();
  const std::vector<Constraint> constraints = {constraint(0, std::nullopt, 3, 6)};
  for (const Flag& flag : flags) {
    for (const bool on : {false, true}) {
      DetectionSettings settings;
      settings.*flag.setting = on;
      std::ostringstream json, text, html;
      write_detection_json(json, take, settings, constraints, DetectionCounts{3, 0, {}});
      write_detection_text(text, take, settings, constraints, DetectionCounts{3, 0, {}});
      write_html_report(html, take, settings, constraints, DetectionCounts{3, 0, {}});
      EXPECT_EQ(nlohmann::json::parse(json.str())["parameters"][flag.key], on) << flag.key;
      EXPECT_EQ(text.str().find(flag.text) != std::string::npos, on) << flag.key;
      EXPECT_EQ(html.str().find(flag.html) != std::string::npos, on) << flag.key;
    }
  }
}

// A file's labelled foot strikes and offs beside the found ones: the nearest of the same
// side and kind, in the JSON per event and in the text as one line.
TEST(DetectionWriter, ReportsSetTheLabelledEventsBesideTheFoundOnes) {
  Take take = markers();
  take.objects[0].name = "LFOOT";
  take.objects[1].name = "RHEE";  // a marker of no foot here: a foot needs foot or ankle
  take.objects[1].prop = false;
  // Left footprint 3-6: a strike at 3, an off at 6.
  const std::vector<Constraint> constraints = {constraint(0, std::nullopt, 3, 6)};
  take.labelled_events = {{0, "Left", "Foot Strike", 0.05, 5},
                          {0, "Left", "Foot Off", 0.07, 7},
                          {0, "Right", "Foot Strike", 0.02, 2},         // no right foot found
                          {0, "General", "Event", 0.04, 4},             // no side: not matched
                          {0, "Left", "Foot Off", 0.5, std::nullopt}};  // outside the take
  std::ostringstream json, text, html;
  write_detection_json(json, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_html_report(html, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  // The HTML says it too, and marks the left foot's two labelled events on its chart.
  EXPECT_NE(html.str().find("<th>labelled events</th><td>3 foot strikes"), std::string::npos);
  EXPECT_NE(html.str().find("<line class=\"strike\""), std::string::npos);
  EXPECT_NE(html.str().find("<line class=\"off\""), std::string::npos);
  const nlohmann::json l = nlohmann::json::parse(json.str())["summary"]["labelled_events"];
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0]["label"], "Foot Strike");
  EXPECT_EQ(l[0]["frame"], 5);
  EXPECT_EQ(l[0]["found_frame"], 3);
  EXPECT_EQ(l[0]["error_frames"], -2);
  EXPECT_EQ(l[1]["found_frame"], 6);
  EXPECT_EQ(l[1]["error_frames"], -1);
  EXPECT_TRUE(l[2]["found_frame"].is_null());
  EXPECT_NE(text.str().find("labelled   3 foot strikes and offs in the file: 2 found within 20 "
                            "ms (mean 15 ms), 1 not found"),
            std::string::npos)
      << text.str();
}

TEST(DetectionWriter, JsonCountsTheInterpolatedFramesOfEachConstraint) {
  const Take take = markers();
  const std::vector<Constraint> constraints = {
      constraint(0, std::nullopt, 0, 9),  // the hand's two frames
      constraint(0, 1, 1, 8),             // the hand's two and the box's one
      constraint(1, std::nullopt, 0, 6),  // none: no field
  };
  std::ostringstream out;
  write_detection_json(out, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  const nlohmann::json j = nlohmann::json::parse(out.str());
  ASSERT_EQ(j["constraints"].size(), 3u);
  EXPECT_EQ(j["constraints"][0]["interpolated_frames"], 2);
  EXPECT_EQ(j["constraints"][1]["interpolated_frames"], 3);
  EXPECT_FALSE(j["constraints"][2].contains("interpolated_frames"));
}

TEST(DetectionWriter, SummariesSayHowMuchOfAPropsMotionIsHeld) {
  const Take take = markers();  // object 1 is a prop
  const std::vector<Constraint> constraints = {
      constraint(1, std::nullopt, 0, 3),  // the prop still: frames 4-9 it moves
      constraint(0, 1, 2, 7),             // the hand against it: 4-7 of those
  };
  std::ostringstream json, text, html;
  write_detection_json(json, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  const nlohmann::json props = nlohmann::json::parse(json.str())["summary"]["props"];
  ASSERT_EQ(props.size(), 1u);
  EXPECT_EQ(props[0]["prop"], take.objects[1].name);
  EXPECT_EQ(props[0]["moving_frames"], 6);
  EXPECT_EQ(props[0]["held_frames"], 4);
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_NE(text.str().find("moves on 6 frames, 4 of them (66.7 %) with a constraint"),
            std::string::npos)
      << text.str();
  write_html_report(html, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_NE(html.str().find("moves on 6 frames, 4 of them"), std::string::npos);
  // The other way round, hand as the reference, counts the same; a take without props says
  // nothing of them.
  const std::vector<Constraint> reversed = {constraint(1, std::nullopt, 0, 3),
                                            constraint(1, 0, 2, 7)};
  std::ostringstream again;
  write_detection_json(again, take, DetectionSettings{}, reversed, DetectionCounts{3, 0, {}});
  EXPECT_EQ(nlohmann::json::parse(again.str())["summary"]["props"][0]["held_frames"], 4);
  // Props not examined against other objects (--references world) say so instead.
  DetectionCounts world_only{3, 0, {0, 0}};
  std::ostringstream unexamined, unexamined_text;
  write_detection_json(unexamined, take, DetectionSettings{}, reversed, world_only);
  EXPECT_FALSE(
      nlohmann::json::parse(unexamined.str())["summary"]["props"][0].contains("held_frames"));
  write_detection_text(unexamined_text, take, DetectionSettings{}, reversed, world_only);
  EXPECT_NE(unexamined_text.str().find("moves on 6 frames (not examined against other objects)"),
            std::string::npos);
  Take no_props = take;
  no_props.objects[1].prop = false;
  std::ostringstream none;
  write_detection_json(none, no_props, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_FALSE(nlohmann::json::parse(none.str())["summary"].contains("props"));
}

TEST(DetectionWriter, TextCsvAndHtmlCountTheInterpolatedFramesToo) {
  const Take take = markers();
  const std::vector<Constraint> constraints = {constraint(0, 1, 1, 8),
                                               constraint(1, std::nullopt, 0, 6)};
  std::ostringstream text, csv, html;
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_NE(text.str().find("  (3 interpolated)\n"), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("interpolated)", text.str().find("(3 interpolated)") + 16),
            std::string::npos);  // once: the other constraint has none
  write_constraints_csv(csv, take, constraints);
  std::istringstream rows(csv.str());
  std::string header, first, second;
  std::getline(rows, header);
  std::getline(rows, first);
  std::getline(rows, second);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "interpolated_frames");
  EXPECT_EQ(first.substr(first.rfind(',') + 1), "3");
  EXPECT_EQ(second.substr(second.rfind(',') + 1), "0");
  write_html_report(html, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_NE(html.str().find(", 3 frames interpolated"), std::string::npos);
  // The timeline shades the filled frames of each row's object or reference: frames 2-3
  // (the hand) and 7 (the box) on hand / box, 7 on box / world; the key says what they are.
  const std::string h = html.str();
  std::size_t gaps = 0;
  for (std::size_t at = h.find("<rect class=\"gap\""); at != std::string::npos;
       at = h.find("<rect class=\"gap\"", at + 1)) {
    ++gaps;
  }
  EXPECT_EQ(gaps, 3u);
  EXPECT_NE(h.find("<title>frames 2-3 filled in, not measured</title>"), std::string::npos);
  EXPECT_NE(h.find("<title>frame 7 filled in, not measured</title>"), std::string::npos);
  EXPECT_NE(h.find("<span class=\"k-gap\"></span>filled in"), std::string::npos);
  std::ostringstream measured;
  Take seen = markers();
  for (Object& o : seen.objects) {
    o.filled.clear();
  }
  write_html_report(measured, seen, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_EQ(measured.str().find("class=\"gap\""), std::string::npos);
  EXPECT_EQ(measured.str().find("k-gap\">"), std::string::npos);
  EXPECT_EQ(measured.str().find("id=\"gaps\""), std::string::npos);
}

// The summaries say how many objects have gaps and how many constraints span them, and point
// to --split-at-gaps; split at gaps, that constraints end there; without gaps, nothing.
TEST(DetectionWriter, SummariesCountTheObjectsWithGapsAndTheConstraintsOverThem) {
  const Take take = markers();  // the hand filled on frames 2-3, the box on 7
  const std::vector<Constraint> constraints = {constraint(0, 1, 1, 8),
                                               constraint(1, std::nullopt, 0, 6)};
  std::ostringstream text, json, html;
  write_detection_text(text, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_detection_json(json, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  write_html_report(html, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_NE(text.str().find("\ngaps      2 of 2 objects filled in on some frames (up to 2 each)\n"
                            "          1 constraint spans such frames; --split-at-gaps ends "
                            "constraints there\n"),
            std::string::npos)
      << text.str();
  const nlohmann::json gaps = nlohmann::json::parse(json.str())["summary"]["gaps"];
  EXPECT_EQ(gaps, nlohmann::json({{"objects", 2}, {"most_frames", 2}, {"constraints", 1}}));
  EXPECT_NE(html.str().find("<td id=\"gaps\">2 of 2 objects filled in on some frames (up to 2 "
                            "each); 1 constraint spans such frames"),
            std::string::npos);
  DetectionSettings split;
  split.split_at_gaps = true;
  std::ostringstream split_text;
  write_detection_text(split_text, take, split, {}, DetectionCounts{3, 0, {}});
  EXPECT_NE(split_text.str().find("(up to 2 each)\n          constraints end there (split at "
                                  "gaps)\n"),
            std::string::npos);
  Take seen = markers();
  for (Object& o : seen.objects) {
    o.filled.clear();
  }
  std::ostringstream plain_text, plain_json;
  write_detection_text(plain_text, seen, DetectionSettings{}, constraints,
                       DetectionCounts{3, 0, {}});
  write_detection_json(plain_json, seen, DetectionSettings{}, constraints,
                       DetectionCounts{3, 0, {}});
  EXPECT_EQ(plain_text.str().find("\ngaps "), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(plain_json.str())["summary"].contains("gaps"));
}

// A file of several clips: every report says which were read, so that none is left out
// unannounced; takes without clips (BVH, C3D) say nothing of them.
TEST(DetectionWriter, ReportsListTheClipsOfAFileOfSeveral) {
  Take take = markers();
  take.files = {"clips.fbx"};
  std::ostringstream plain_text, plain_json;
  write_detection_text(plain_text, take, DetectionSettings{}, {}, DetectionCounts{});
  write_detection_json(plain_json, take, DetectionSettings{}, {}, DetectionCounts{});
  EXPECT_EQ(plain_text.str().find("\nclips "), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(plain_json.str())["take"].contains("clips"));
  take.clips = {{0, "idle", false}, {0, "walk & run", true}};
  std::ostringstream text, json, html;
  write_detection_text(text, take, DetectionSettings{}, {}, DetectionCounts{});
  EXPECT_NE(text.str().find("\nclips     1 'idle', 2 'walk & run' (read)\n"), std::string::npos)
      << text.str();
  write_detection_json(json, take, DetectionSettings{}, {}, DetectionCounts{});
  const nlohmann::json j = nlohmann::json::parse(json.str());
  ASSERT_EQ(j["take"]["clips"].size(), 2u);
  EXPECT_EQ(j["take"]["clips"][1]["name"], "walk & run");
  EXPECT_EQ(j["take"]["clips"][1]["read"], true);
  write_html_report(html, take, DetectionSettings{}, {}, DetectionCounts{});
  EXPECT_NE(html.str().find("<th>clips</th><td>1 'idle', 2 'walk &amp; run' (read)</td>"),
            std::string::npos);
}

TEST(DetectionWriter, ReportsCountTheConstraintsImpliedThroughTheWorldAndAlongSkeletons) {
  const Take take = markers();
  const std::vector<Constraint> constraints = {constraint(1, std::nullopt, 0, 6)};
  std::ostringstream json, text, html, quiet;
  const DetectionCounts counts{3, 0, {}, 5, 7};
  write_detection_json(json, take, DetectionSettings{}, constraints, counts);
  const nlohmann::json summary = nlohmann::json::parse(json.str())["summary"];
  EXPECT_EQ(summary["implied_through_world"], 5);
  EXPECT_EQ(summary["implied_along_skeleton"], 7);
  write_detection_text(text, take, DetectionSettings{}, constraints, counts);
  EXPECT_NE(text.str().find("\nimplied   5 more between objects, both still against the world"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("\nimplied   7 more between segments, through a segment between"),
            std::string::npos)
      << text.str();
  write_html_report(html, take, DetectionSettings{}, constraints, counts);
  EXPECT_NE(html.str().find("<th>implied</th><td>5 more"), std::string::npos);
  EXPECT_NE(html.str().find("<th>implied</th><td>7 more between segments"), std::string::npos);
  write_detection_text(quiet, take, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
  EXPECT_EQ(quiet.str().find("implied"), std::string::npos);  // none: no line
}

// The pairs whose speed tolerance their jitter raised are listed with the tolerance used, in
// the JSON summary, the text summary (the largest, naming its pair while the line fits in
// 100 columns) and the HTML settings; no key, line or row when none was.
TEST(DetectionWriter, ReportsListTheSpeedTolerancesRaisedByJitter) {
  const Take take = markers();
  const std::vector<Constraint> constraints = {constraint(1, std::nullopt, 0, 6)};
  DetectionCounts counts{3, 0, {}};
  counts.raised_speed_tolerances = {{0, std::nullopt, 0.75}, {1, 0, 1.25}};
  std::ostringstream json, text, html;
  write_detection_json(json, take, DetectionSettings{}, constraints, counts);
  const nlohmann::json raised =
      nlohmann::json::parse(json.str())["summary"]["raised_speed_tolerances"];
  ASSERT_EQ(raised.size(), 2u);
  EXPECT_EQ(
      raised[0],
      nlohmann::json({{"object", "hand"}, {"reference", "world"}, {"speed_tolerance", 0.75}}));
  EXPECT_EQ(raised[1]["object"], "box");
  EXPECT_EQ(raised[1]["reference"], "hand");
  EXPECT_EQ(raised[1]["speed_tolerance"], 1.25);
  write_detection_text(text, take, DetectionSettings{}, constraints, counts);
  EXPECT_NE(text.str().find("\njitter    raised the speed tolerance of 2 of 3 pairs, up to 1.25 "
                            "m/s (box against hand)\n"),
            std::string::npos)
      << text.str();
  write_html_report(html, take, DetectionSettings{}, constraints, counts);
  EXPECT_NE(html.str().find("<summary>raised the speed tolerance of 2 of 3 pairs, up to 1.25 m/s "
                            "(box against hand)</summary><div>hand against world: 0.75 m/s</div>"
                            "<div>box against hand: 1.25 m/s</div>"),
            std::string::npos);

  // A long name leaves the pair out of the text line, not the count.
  Take long_names = take;
  long_names.objects[1].name = std::string(40, 'b');
  std::ostringstream wide;
  write_detection_text(wide, long_names, DetectionSettings{}, constraints, counts);
  const std::size_t at = wide.str().find("\njitter    ");
  ASSERT_NE(at, std::string::npos);
  const std::string line = wide.str().substr(at + 1, wide.str().find('\n', at + 1) - at - 1);
  EXPECT_EQ(line, "jitter    raised the speed tolerance of 2 of 3 pairs, up to 1.25 m/s");

  std::ostringstream quiet_json, quiet_text, quiet_html;
  const DetectionCounts none{3, 0, {}};
  write_detection_json(quiet_json, take, DetectionSettings{}, constraints, none);
  EXPECT_FALSE(
      nlohmann::json::parse(quiet_json.str())["summary"].contains("raised_speed_tolerances"));
  write_detection_text(quiet_text, take, DetectionSettings{}, constraints, none);
  EXPECT_EQ(quiet_text.str().find("jitter"), std::string::npos);
  write_html_report(quiet_html, take, DetectionSettings{}, constraints, none);
  EXPECT_EQ(quiet_html.str().find("id=\"raised\""), std::string::npos);
}

// The timeline's labels column fits long names (a file's stem before each name, as when
// several files form the take), and a name too long for it shows its end, whole on hover.
TEST(DetectionWriter, HtmlTimelineLabelsFitLongNames) {
  Take take = markers();
  const std::vector<Constraint> constraints = {constraint(0, std::nullopt, 0, 6),
                                               constraint(1, 0, 1, 8)};
  const auto svg_width = [&](const Take& t) {
    std::ostringstream html;
    write_html_report(html, t, DetectionSettings{}, constraints, DetectionCounts{3, 0, {}});
    const std::string page = html.str();
    const std::size_t at = page.find("<svg id=\"timeline\" width=\"");
    EXPECT_NE(at, std::string::npos);
    return std::make_pair(std::stod(page.substr(at + 26)), page);
  };
  EXPECT_EQ(svg_width(take).first, 1000.0);  // short names: the 260 px column

  take.objects[0].name = "manipnet_mug1_leftHand:THUMB_CMC_FE";  // 43 characters with " / world"
  const auto [wide, page] = svg_width(take);
  EXPECT_EQ(wide, 12.0 + 7.0 * 43 + 740);
  EXPECT_NE(page.find("class=\"row\">manipnet_mug1_leftHand:THUMB_CMC_FE / world</text>"),
            std::string::npos);

  take.objects[0].name = std::string(60, 'a') + "_tail_\xc3\xa9_end";  // 72 bytes, an é among them
  const auto [widest, long_page] = svg_width(take);
  EXPECT_EQ(widest, 12.0 + 7.0 * 68 + 740);
  const std::string full = take.objects[0].name + " / world";
  EXPECT_NE(long_page.find("class=\"row\"><title>" + full + "</title>\u2026" +
                           full.substr(full.size() - 67) + "</text>"),
            std::string::npos);
}

// The top view draws a line 0.1 m either side of its point, or a fortieth of the scene's
// width when that is less: a hand's hinges over a table top stay apart.
TEST(DetectionWriter, HtmlTopViewLinesScaleWithTheScene) {
  const auto line_length = [](double scene_mm) {
    const Take take = markers();  // millimetres, +Y up (no feet): the ground is x and z
    Constraint hinge = constraint(0, std::nullopt, 0, 6, ConstraintKind::line);
    hinge.direction = Eigen::Vector3d::UnitX();
    Constraint far = constraint(1, std::nullopt, 0, 6);
    far.point = Eigen::Vector3d(scene_mm, 0, 0);
    std::ostringstream html;
    write_html_report(html, take, DetectionSettings{}, {hinge, far}, DetectionCounts{2, 0, {}});
    const std::string page = html.str();
    const std::size_t at = page.find("<line x1=\"", page.find("id=\"topview\""));
    EXPECT_NE(at, std::string::npos);
    const double x1 = std::stod(page.substr(at + 10));
    const double x2 = std::stod(page.substr(page.find("x2=\"", at) + 4));
    return (x2 - x1) / (920.0 / scene_mm);  // in millimetres: 920 px across the scene
  };
  EXPECT_NEAR(line_length(400.0), 20.0, 1e-3);    // a fortieth of 400 mm either side
  EXPECT_NEAR(line_length(8000.0), 200.0, 1e-3);  // 0.1 m either side
}

}  // namespace
}  // namespace stillpoint
