#pragma once
// Sine and cosine of angles in degrees, as BVH files give them.
//
// Hand-written rather than std::sin(deg * pi / 180): the reduction is by whole quarter turns in
// degrees, which is exact (x - 90 k is representable for every double x below 2^52), so every
// multiple of 90 degrees gives exact zeros and ones, and there is no rounding of the argument
// to radians; the result is the same bits on every x86-64 CPU (glibc picks its sine code by CPU
// at run time, FMA or not); and the batch form runs two angles per instruction (posing a take
// is three angles per joint and frame). Accuracy: within 1 ulp of the true value of the
// given angle (tested against long double), where std::sin(deg * pi / 180) rounds the angle
// to radians first: near multiples of 180 degrees that leaves about 1e-16 absolute, many ulp
// of the small result.

#include <cstddef>

namespace stillpoint {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

// sin and cos of `degrees`. Finite inputs of any size (beyond 1e9 degrees the reduction goes
// through std::fmod, exactly too); NaN and infinities give NaN.
SinCos sincos_degrees(double degrees);

// The same for n angles: sines[i], cosines[i] of degrees[i], bit for bit as sincos_degrees.
void sincos_degrees(const double* degrees, std::size_t n, double* sines, double* cosines);

}  // namespace stillpoint
