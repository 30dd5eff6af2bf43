#include "io/frame_grid.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stillpoint {
namespace {

// The key times of `channels` channels keyed on frames [0, frames) at `fps`.
std::vector<double> keyed(int channels, int frames, double fps) {
  std::vector<double> out;
  for (int c = 0; c < channels; ++c) {
    for (int f = 0; f < frames; ++f) {
      out.push_back(f / fps);
    }
  }
  return out;
}

TEST(FrameGrid, KeysOnEveryFrame) {
  const std::vector<double> grid = frame_grid(keyed(3, 10, 30.0));
  ASSERT_EQ(grid.size(), 10u);
  for (int f = 0; f < 10; ++f) {
    EXPECT_DOUBLE_EQ(grid[f], f / 30.0);
  }
}

TEST(FrameGrid, SkippedFramesAreFrames) {
  const std::vector<double> grid = frame_grid({0.0, 1 / 24.0, 2 / 24.0, 4 / 24.0});
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_NEAR(grid[3], 3 / 24.0, 1e-12);
}

// Blender's FBX export: one bone keyed 0.0098 frame before frame 5 as well as on it, the other
// bones on frame 5 only. Before, the stray key made the smallest spacing 0.0098 frame, on whose
// grid the other keys do not lie: no grid at all.
TEST(FrameGrid, AStrayKeyBesideAFrameOfMoreKeysIsThatFrame) {
  for (const double stray : {0.0098, 0.01}) {
    std::vector<double> keys = keyed(3, 10, 120.0);
    keys.push_back((5.0 - stray) / 120.0);
    const std::vector<double> grid = frame_grid(keys);
    ASSERT_EQ(grid.size(), 10u) << stray;
    EXPECT_DOUBLE_EQ(grid[5], 5 / 120.0) << stray;  // the time most keys give
  }
}

// Times as close, each given by as many keys (one channel keyed on frames 0, 1, 300 and 600),
// are frames of their own: the grid is the finer one.
TEST(FrameGrid, CloseKeysOfEqualWeightAreFramesOfTheirOwn) {
  const std::vector<double> grid = frame_grid({0.0, 1 / 30.0, 10.0, 20.0});
  ASSERT_EQ(grid.size(), 601u);
  EXPECT_NEAR(grid[300], 10.0, 1e-12);
}

// Blender's glTF export of a 4000-frame take at 120 fps: frame f at float32(f / 120) s. The
// rounding shortens the smallest spacing by 2.4e-4 of a frame, which over 4000 frames
// counted one frame too many, on whose grid the keys do not lie: no grid at all.
TEST(FrameGrid, ThousandsOfFloat32TimesAreCountedFrameByFrame) {
  std::vector<double> keys;
  for (int c = 0; c < 3; ++c) {
    for (int f = 1; f <= 4000; ++f) {
      keys.push_back(static_cast<float>(f / 120.0));
    }
  }
  const std::vector<double> grid = frame_grid(keys);
  ASSERT_EQ(grid.size(), 4000u);
  for (int f = 1; f <= 4000; ++f) {
    EXPECT_EQ(grid[static_cast<std::size_t>(f - 1)], static_cast<float>(f / 120.0)) << f;
  }
}

TEST(FrameGrid, KeysOffAnyGridGiveNone) {
  EXPECT_TRUE(frame_grid({0.0, 0.1, 0.25}).empty());
  EXPECT_TRUE(frame_grid({0.5}).empty());
  EXPECT_TRUE(frame_grid({0.5, 0.5}).empty());
  EXPECT_TRUE(frame_grid({}).empty());
}

TEST(FrameGrid, BoundedByTheKeysThereAre) {
  EXPECT_EQ(frame_grid({0.0, 0.001, 100.0}).size(), 100001u);  // within 100 000 frames
  EXPECT_TRUE(frame_grid({0.0, 0.0001, 100.0}).empty());       // a million frames of 3 keys
}

}  // namespace
}  // namespace stillpoint
