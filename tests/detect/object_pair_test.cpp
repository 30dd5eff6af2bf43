#include "detect/object_pair.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace stillpoint {
namespace {

// Hips -> Foot, and a prop Ball.
Take small_take() {
  Take t;
  t.frames = 1;
  for (const char* n : {"Hips", "Foot", "Ball"}) {
    Object o;
    o.name = n;
    o.world.resize(1);
    t.objects.push_back(o);
  }
  t.objects[1].parent = 0;
  t.objects[2].prop = true;
  return t;
}

TEST(ObjectPair, DefaultIsWorldAndProps) {
  const auto pairs = select_pairs(small_take(), {});
  ASSERT_EQ(pairs.size(), 5u);  // Hips/world, Hips/Ball, Foot/world, Foot/Ball, Ball/world
  EXPECT_FALSE(pairs[0].reference);
  EXPECT_EQ(pairs[1].reference, 2u);
  EXPECT_EQ(pairs[4].object, 2u);
  EXPECT_FALSE(pairs[4].reference);
}

TEST(ObjectPair, AllTakesEachUnorderedPairOnce) {
  DetectionSettings s;
  s.references = {"all"};
  const auto pairs = select_pairs(small_take(), s);
  // 3 against the world, then Foot/Hips, Ball/Hips, Ball/Foot.
  ASSERT_EQ(pairs.size(), 6u);
  std::size_t against_objects = 0;
  for (const auto& p : pairs) {
    if (p.reference) {
      EXPECT_GT(p.object, *p.reference);
      ++against_objects;
    }
  }
  EXPECT_EQ(against_objects, 3u);
}

TEST(ObjectPair, NamedSelectionsAndUnknownNames) {
  DetectionSettings s;
  s.objects = {"Foot"};
  s.references = {"Hips"};
  const auto pairs = select_pairs(small_take(), s);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].object, 1u);
  EXPECT_EQ(pairs[0].reference, 0u);
  s.objects = {"Tail"};
  EXPECT_THROW(select_pairs(small_take(), s), std::invalid_argument);
  // A zone radius for an object the take does not have (it was ignored).
  s.objects = {"Foot"};
  s.zone_radii = {{"Foot", 0.2}};
  EXPECT_EQ(select_pairs(small_take(), s).size(), 1u);
  s.zone_radii = {{"Tail", 0.2}};
  try {
    select_pairs(small_take(), s);
    ADD_FAILURE() << "no error for --zone Tail";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown object 'Tail' in --zone"), std::string::npos)
        << e.what();
  }
}

// Thousands of one-joint ROOTs are as many props, each a reference for every object: past
// kMaxPairs pairs the selection is an error naming the take, before any is stored.
TEST(ObjectPair, TooManyPairsIsAnErrorNamingTheTake) {
  const auto props = [](std::size_t n) {
    Take t;
    t.files = {"roots.bvh"};
    t.frames = 1;
    t.objects.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      t.objects[i].name = "r" + std::to_string(i);
      t.objects[i].prop = true;
    }
    return t;
  };
  // n against the world and n (n - 1) / 2 between props.
  EXPECT_EQ(select_pairs(props(1413), {}).size(), 1413u + 1413u * 1412u / 2u);
  try {
    select_pairs(props(1415), {});
    ADD_FAILURE();
  } catch (const std::length_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "roots.bvh: its 1415 objects (1415 of them props) make more than 1000000 object "
              "pairs, expected at most that many; choose some with --objects or --references");
  }
  DetectionSettings few;
  few.objects = {"r0", "r1"};
  EXPECT_EQ(select_pairs(props(1415), few).size(), 2u + 2u * 1414u - 1u);
}

}  // namespace
}  // namespace stillpoint
