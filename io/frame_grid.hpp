#pragma once
// The frames of an animation file whose keys are times (glTF, FBX): the regular grid on which
// its keys lie.

#include <vector>

namespace stillpoint {

// The frame times (seconds, ascending) of a take from the key times of all its channels
// (seconds, any order, each channel's keys included once per key): the grid first + k * dt on
// which every key lies to 1 % of dt, dt the smallest spacing of distinct frames (the frames
// counted gap by gap when float32 rounding of thousands of times miscounts them end to end). A
// channel may skip frames (exporters drop keys an interpolation restores); the frame times are the
// keys' own where a key falls on the frame. Times are one frame:
// - when two float32 steps apart or less (channels round a frame's time differently);
// - when closer than 5 % of the median spacing of distinct times and one of them is given by
//   more keys than each other, at that one's time: Blender's FBX export writes, for some
//   bones, a key 0.01 frame before a frame that the other bones key on it, which would
//   otherwise make the grid a hundred times finer (or no grid at all).
// Empty when there are fewer than two distinct times, when they lie on no such grid, or when
// it would have over 100 000 frames and over 64 per distinct time (a bound on what a file of
// that many keys can ask to allocate).
std::vector<double> frame_grid(std::vector<double> key_times);

}  // namespace stillpoint
