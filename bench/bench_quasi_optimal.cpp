// quasi_optimal timings: the root finding alone (solve_quasi_optimal) and the whole solver::solve() call
// (validation, root finding, Profile with its peak scan, independent RK4 verification), on the paper's case and on
// a fixed random set. Run: build/bin/bench_quasi_optimal (see bench/README.md for the recorded figures).
#include <benchmark/benchmark.h>

#include <array>
#include <random>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace {

using poinsot::solver::BoundaryConditions;
using poinsot::solver::Quat;
using poinsot::solver::Vec3;
namespace solver = poinsot::solver;

constexpr std::size_t kRandomCases = 64;
constexpr double kT_s = 60.0;

/// Uniform random attitudes and rates up to 1.5 rad per manoeuvre time, as in the test sweep; split into the
/// cases with a root and those without, which cost very differently (a no_root answer tries every seed).
struct RandomSet {
  std::array<BoundaryConditions, kRandomCases> solvable;
  std::array<BoundaryConditions, kRandomCases> unsolvable;
};

const RandomSet& random_set() {
  static const RandomSet set = [] {
    RandomSet s;
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto quat = [&] { return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized(); };
    // The explicit return type matters: an Eigen expression returned by value would dangle.
    auto rate = [&]() -> Vec3 { return Vec3{n(rng), n(rng), n(rng)}.normalized() * (1.5 * u(rng)); };
    std::size_t ns = 0, nu = 0;
    for (int attempt = 0; attempt < 100000 && (ns < kRandomCases || nu < kRandomCases); ++attempt) {
      const BoundaryConditions bc{quat(), rate(), quat(), rate()};
      if (solver::solve_quasi_optimal(bc).ok()) {
        if (ns < kRandomCases) s.solvable[ns++] = bc;
      } else if (nu < kRandomCases) {
        s.unsolvable[nu++] = bc;
      }
    }
    return s;
  }();
  return set;
}

solver::SolveOptions quasi_only() {
  solver::SolveOptions o;
  o.method = solver::Method::quasi_optimal;
  return o;
}

void RootFinding_Paper(benchmark::State& state) {
  const BoundaryConditions bc = poinsot::test::paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_quasi_optimal(bc));
}
BENCHMARK(RootFinding_Paper);

void RootFinding_RandomSolvable(benchmark::State& state) {
  const auto& cases = random_set().solvable;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_quasi_optimal(cases[i++ % kRandomCases]));
}
BENCHMARK(RootFinding_RandomSolvable);

void RootFinding_RandomNoRoot(benchmark::State& state) {
  const auto& cases = random_set().unsolvable;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_quasi_optimal(cases[i++ % kRandomCases]));
}
BENCHMARK(RootFinding_RandomNoRoot);

void RootFinding_Table7Family(benchmark::State& state) {
  const BoundaryConditions bc = poinsot::test::table7_case(120.0);
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_quasi_optimal(bc));
}
BENCHMARK(RootFinding_Table7Family);

void Solve_Paper(benchmark::State& state) {
  const solver::ManeuverSpec spec = poinsot::test::to_spec(poinsot::test::paper_case(), kT_s);
  const solver::SolveOptions o = quasi_only();
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve(spec, o));
}
BENCHMARK(Solve_Paper);

void Solve_RandomSolvable(benchmark::State& state) {
  std::array<solver::ManeuverSpec, kRandomCases> specs;
  for (std::size_t i = 0; i < kRandomCases; ++i) specs[i] = poinsot::test::to_spec(random_set().solvable[i], kT_s);
  const solver::SolveOptions o = quasi_only();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve(specs[i++ % kRandomCases], o));
}
BENCHMARK(Solve_RandomSolvable);

}  // namespace

BENCHMARK_MAIN();
