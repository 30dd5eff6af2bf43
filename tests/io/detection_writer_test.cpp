#include "io/detection_writer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

Constraint constraint(std::size_t object, std::optional<std::size_t> reference, std::size_t start,
                      std::size_t end) {
  Constraint c;
  c.object = object;
  c.reference = reference;
  c.kind = ConstraintKind::point;
  c.start = start;
  c.end = end;
  return c;
}

TEST(DetectionWriter, JsonCountsTheInterpolatedFramesOfEachConstraint) {
  const Take take = markers();
  const std::vector<Constraint> constraints = {
      constraint(0, std::nullopt, 0, 9),  // the hand's two frames
      constraint(0, 1, 1, 8),             // the hand's two and the box's one
      constraint(1, std::nullopt, 0, 6),  // none: no field
  };
  std::ostringstream out;
  write_detection_json(out, take, DetectionSettings{}, constraints, DetectionCounts{3, 0});
  const nlohmann::json j = nlohmann::json::parse(out.str());
  ASSERT_EQ(j["constraints"].size(), 3u);
  EXPECT_EQ(j["constraints"][0]["interpolated_frames"], 2);
  EXPECT_EQ(j["constraints"][1]["interpolated_frames"], 3);
  EXPECT_FALSE(j["constraints"][2].contains("interpolated_frames"));
}

}  // namespace
}  // namespace stillpoint
