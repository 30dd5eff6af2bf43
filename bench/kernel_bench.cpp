// The fits' 3x3 eigen-decomposition (kernel/symmetric_eigen3) against Eigen's closed form it
// replaced, and BVH angles' sine and cosine (kernel/sincos_degrees) against std::sin and
// std::cos of the angle in radians, on the same inputs.

#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Eigenvalues>

#include "kernel/sincos_degrees.hpp"
#include "kernel/symmetric_eigen3.hpp"

namespace {

using namespace stillpoint;

// 10 000 symmetric matrices of normal entries, the same every run.
const std::vector<Eigen::Matrix3d>& matrices() {
  static const std::vector<Eigen::Matrix3d> out = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g;
    std::vector<Eigen::Matrix3d> m(10000);
    for (Eigen::Matrix3d& a : m) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c <= r; ++c) {
          a(r, c) = a(c, r) = g(rng);
        }
      }
    }
    return m;
  }();
  return out;
}

void BM_SymmetricEigen3(benchmark::State& state) {
  for (auto _ : state) {
    for (const Eigen::Matrix3d& a : matrices()) {
      benchmark::DoNotOptimize(symmetric_eigen3(a));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(matrices().size()));
}
BENCHMARK(BM_SymmetricEigen3)->Unit(benchmark::kMicrosecond);

void BM_EigenComputeDirect(benchmark::State& state) {
  for (auto _ : state) {
    for (const Eigen::Matrix3d& a : matrices()) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e;
      e.computeDirect(a);
      benchmark::DoNotOptimize(e.eigenvalues());
      benchmark::DoNotOptimize(e.eigenvectors());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(matrices().size()));
}
BENCHMARK(BM_EigenComputeDirect)->Unit(benchmark::kMicrosecond);

// 62 random angles in degrees, as many as a frame of the bundled CMU take has channels.
const std::vector<double>& angles() {
  static const std::vector<double> out = [] {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-180.0, 180.0);
    std::vector<double> a(62);
    for (double& x : a) {
      x = u(rng);
    }
    return a;
  }();
  return out;
}

void BM_SincosDegreesBatch(benchmark::State& state) {
  std::vector<double> s(angles().size()), c(angles().size());
  for (auto _ : state) {
    sincos_degrees(angles().data(), angles().size(), s.data(), c.data());
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(angles().size()));
}
BENCHMARK(BM_SincosDegreesBatch);

void BM_StdSinCosOfRadians(benchmark::State& state) {
  std::vector<double> s(angles().size()), c(angles().size());
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < angles().size(); ++i) {
      s[i] = std::sin(angles()[i] * kDegree);
      c[i] = std::cos(angles()[i] * kDegree);
    }
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(angles().size()));
}
BENCHMARK(BM_StdSinCosOfRadians);

}  // namespace
