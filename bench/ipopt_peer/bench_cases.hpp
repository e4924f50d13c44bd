// The manoeuvres the solver-vs-IPOPT benchmark flies: the paper's case (6.6)–(6.7) and a fixed pseudo-random set.
// The generator is spelled out (splitmix64, not <random> distributions) so the set is the same on every stdlib.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/quaternion.hpp"

namespace poinsot::bench {

struct BenchCase {
  std::string name;
  solver::BoundaryConditions bc;
  bool eigenaxis = false;  ///< rates along the rotation axis: the eigen-axis slew is exact
};

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  double uniform() {  // [0, 1)
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  solver::Vec3 unit_vector() {
    const double z = uniform(-1.0, 1.0);
    const double phi = uniform(0.0, 2.0 * std::numbers::pi);
    const double r = std::sqrt(1.0 - z * z);
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::uint64_t s_;
};

/// (6.6)–(6.7) with ΛT = Λ0 ∘ exp{e·27.5°/2} (NOTES.md §2: classical J = 0.47813).
inline BenchCase paper_bench_case() {
  return {"paper_6.6", test::paper_case(), false};
}

/// `generic` random manoeuvres (angle to 180°, |ω0|, |ωT| to 1.5 rad per manoeuvre time, as in issue 2's sweep)
/// followed by `plane` eigen-axis ones (rates along the axis), dimensionless.
inline std::vector<BenchCase> random_bench_cases(int generic = 16, int plane = 4, std::uint64_t seed = 20261213) {
  SplitMix64 rng(seed);
  std::vector<BenchCase> cases;
  for (int i = 0; i < generic + plane; ++i) {
    const bool along = i >= generic;
    const solver::Quat q0 = solver::exp_unit(rng.unit_vector(), rng.uniform(0.0, 2.0 * std::numbers::pi));
    const solver::Vec3 e = rng.unit_vector();
    const double angle = rng.uniform(0.0, std::numbers::pi);
    const solver::Quat qT = q0 * solver::exp_unit(e, angle);
    solver::Vec3 w0;
    solver::Vec3 wT;
    if (along) {
      w0 = e * rng.uniform(-1.5, 1.5);
      wT = e * rng.uniform(-1.5, 1.5);
    } else {
      w0 = rng.unit_vector() * rng.uniform(0.0, 1.5);
      wT = rng.unit_vector() * rng.uniform(0.0, 1.5);
    }
    cases.push_back({(along ? "plane_" : "random_") + std::to_string(i), {q0, w0, qT, wT}, along});
  }
  return cases;
}

}  // namespace poinsot::bench
