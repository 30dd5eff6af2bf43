// foot_parts and the footprints of summarize: a skeleton's foot is its subtree; a marker
// take's foot also holds its side's foot markers and segments.

#include "io/report_summary.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace stillpoint {
namespace {

Take named(const std::vector<std::pair<std::string, std::optional<std::size_t>>>& objects,
           std::size_t frames = 10) {
  Take take;
  take.frames = frames;
  take.fps = 100.0;
  for (const auto& [name, parent] : objects) {
    Object o;
    o.name = name;
    o.parent = parent;
    o.world.resize(frames);
    take.objects.push_back(o);
  }
  return take;
}

// Objects without parents, as a C3D file's markers are.
Take markers(const std::vector<std::string>& labels, std::size_t frames = 10) {
  std::vector<std::pair<std::string, std::optional<std::size_t>>> objects;
  for (const std::string& label : labels) {
    objects.emplace_back(label, std::nullopt);
  }
  return named(objects, frames);
}

std::vector<std::string> names(const Take& take, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (const std::size_t i : parts) {
    out.push_back(take.objects[i].name);
  }
  return out;
}

TEST(FootParts, ASkeletonsFootIsItsSubtree) {
  Take take = named({{"Hips", std::nullopt},
                     {"LeftUpLeg", 0},
                     {"LeftFoot", 1},
                     {"LeftToeBase", 2},
                     {"RightFoot", 0},
                     {"LToe", std::nullopt},  // a root of its own: a prop, not a marker
                     {"LHEE", std::nullopt}});
  take.objects[5].prop = true;
  EXPECT_EQ(names(take, foot_parts(take, 2)),
            (std::vector<std::string>{"LeftFoot", "LeftToeBase", "LHEE"}));
  EXPECT_EQ(names(take, foot_parts(take, 4)), (std::vector<std::string>{"RightFoot"}));
}

TEST(FootParts, AMarkerTakesFootHoldsItsSidesFootMarkersAndSegments) {
  const Take take =
      markers({"LFOOT_CGM_2.4", "LTOES_CGM_2.4O", "LFO", "LHEE", "LTOE", "lfmh", "LVMH", "LANK",
               "LKNE", "RHEE", "Other:LHEE", "LeftHeel", "Daphnee:LTOE"});
  EXPECT_EQ(names(take, foot_parts(take, 0)),
            (std::vector<std::string>{"LFOOT_CGM_2.4", "LTOES_CGM_2.4O", "LFO", "LHEE", "LTOE",
                                      "LVMH", "LANK", "LeftHeel"}));
  // A foot without a side in its name has only its subtree.
  const Take plain = markers({"foot", "LHEE"});
  EXPECT_EQ(names(plain, foot_parts(plain, 0)), (std::vector<std::string>{"foot"}));
}

TEST(FootParts, NamesGiveTheirSideByPrefixOrSuffix) {
  EXPECT_EQ(name_side("LFOOT_CGM_2.4"), 'L');
  EXPECT_EQ(name_side("Daphnee:RHEE"), 'R');
  EXPECT_EQ(name_side("RightFoot"), 'R');
  EXPECT_EQ(name_side("leftfoot"), 'L');
  EXPECT_EQ(name_side("Foot_L"), 'L');
  EXPECT_EQ(name_side("foot.r"), 'R');
  EXPECT_EQ(name_side("calcn_r"), 'R');
  EXPECT_EQ(name_side("R.Heel"), 'R');  // OpenSim's marker sets
  EXPECT_EQ(name_side("l_foot"), 'L');
  EXPECT_EQ(name_side("L-Toe"), 'L');
  EXPECT_EQ(name_side("Hips"), 0);
  EXPECT_EQ(name_side("Lfoot"), 0);  // L then a small letter: a word, not a side
  EXPECT_EQ(name_side("Foot_X"), 0);
  EXPECT_EQ(name_side("_L"), 0);
  EXPECT_EQ(name_side("L."), 0);
  // A suffix-named foot takes its side's markers too.
  const Take take = markers({"Foot_L", "LHEE"});
  EXPECT_EQ(names(take, foot_parts(take, 0)), (std::vector<std::string>{"Foot_L", "LHEE"}));
}

TEST(FootParts, FootprintsJoinTheConstraintsOfEveryPart) {
  const Take take = markers({"LFOOT", "LHEE", "LTOE", "RHEE"}, 100);
  const std::vector<Constraint> cs{test::constraint(1, std::nullopt, 10, 30),  // heel strike
                                   test::constraint(2, std::nullopt, 25, 50),  // toe off
                                   test::constraint(0, std::nullopt, 70, 80),
                                   test::constraint(3, std::nullopt, 0, 99),  // the other foot's
                                   test::constraint(1, 2, 5, 95)};            // not the world
  const ReportSummary s = summarize(take, cs);
  ASSERT_EQ(s.feet.size(), 2u);
  EXPECT_EQ(s.feet[0].footprints(), 2u);
  EXPECT_EQ(s.feet[0].frames(), 41u + 11u);
  EXPECT_EQ(s.feet[0].prints,
            (std::vector<std::pair<std::size_t, std::size_t>>{{10, 50}, {70, 80}}));
  // The right side has no foot segment: its heel marker is a foot of its own.
  EXPECT_EQ(s.feet[1].foot, "right foot");
  EXPECT_EQ(s.feet[1].object, 3u);
  EXPECT_EQ(s.feet[1].prints, (std::vector<std::pair<std::size_t, std::size_t>>{{0, 99}}));
}

TEST(FootParts, MarkersAloneMakeAFootPerSubjectAndSide) {
  const Take take = markers({"Ann:LHEE", "Ann:RTOE", "Ann:LTOE", "Ann:LKNE", "Bob:LHEE",
                             "Bob:LFOOT"});  // Bob's left foot segment
  const std::vector<FootSummary> feet = feet_of(take);
  ASSERT_EQ(feet.size(), 3u);
  EXPECT_EQ(feet[0].foot, "Bob:LFOOT");  // segments first
  EXPECT_EQ(names(take, feet[0].parts), (std::vector<std::string>{"Bob:LHEE", "Bob:LFOOT"}));
  EXPECT_EQ(feet[1].foot, "Ann:left foot");
  EXPECT_EQ(names(take, feet[1].parts), (std::vector<std::string>{"Ann:LHEE", "Ann:LTOE"}));
  EXPECT_EQ(feet[1].object, 0u);
  EXPECT_EQ(feet[2].foot, "Ann:right foot");
  EXPECT_EQ(name_side(feet[1].foot), 'L');
  EXPECT_EQ(name_side(feet[2].foot), 'R');
}

// OpenSim's marker sets (Gait2392: R.Heel, R.Toe.Tip, R.Midfoot.Sup, R.Ankle.Lat...), as a
// TRC file gives them: each side's foot markers are one foot, an ankle or midfoot marker no
// foot of its own; knee and shank markers are no part of it.
TEST(FootParts, OpenSimMarkerNamesMakeAFootPerSide) {
  const Take take = markers({"R.Knee.Lat", "R.Ankle.Lat", "R.Ankle.Med", "R.Heel", "R.Midfoot.Sup",
                             "R.Midfoot.Lat", "R.Toe.Tip", "L.Shank.Front", "L.Heel", "L.Toe.Tip",
                             "L.MT5", "V.Sacral"});
  const std::vector<FootSummary> feet = feet_of(take);
  ASSERT_EQ(feet.size(), 2u);
  EXPECT_EQ(feet[0].foot, "right foot");
  EXPECT_EQ(names(take, feet[0].parts),
            (std::vector<std::string>{"R.Ankle.Lat", "R.Ankle.Med", "R.Heel", "R.Midfoot.Sup",
                                      "R.Midfoot.Lat", "R.Toe.Tip"}));
  EXPECT_EQ(feet[1].foot, "left foot");
  EXPECT_EQ(names(take, feet[1].parts), (std::vector<std::string>{"L.Heel", "L.Toe.Tip", "L.MT5"}));
  // A model segment of the foot keeps them, as a C3D file's does.
  const Take with_segment = markers({"R.Heel", "RFOOT", "R.Toe.Tip"});
  ASSERT_EQ(feet_of(with_segment).size(), 1u);
  EXPECT_EQ(names(with_segment, feet_of(with_segment)[0].parts),
            (std::vector<std::string>{"R.Heel", "RFOOT", "R.Toe.Tip"}));
  // In a hierarchy, an ankle joint is still a foot of its own.
  const Take skeleton = named({{"Hips", std::nullopt}, {"L_Ankle", 0}, {"L_Foot", 1}});
  ASSERT_EQ(feet_of(skeleton).size(), 1u);
  EXPECT_EQ(feet_of(skeleton)[0].foot, "L_Ankle");
}

}  // namespace
}  // namespace stillpoint
