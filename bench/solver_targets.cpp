// Issue 15's solver targets judged on a fixed random set, and the measured reason where one is not met: prints a
// Markdown block for bench/run_solver_bench.sh. Per case the best of kRepetitions thread-CPU times, so that a
// preemption on the shared machine does not count as solver time; then the median over the cases.
//
// The seed study answers "why not fewer seeds": root finding stops early when roots_wanted roots (an even number)
// are in hand after min_seeds seeds; stopping at the first root is what a single-seed Newton does. The lowest J
// each seeding misses is counted against the exhaustive search over every seed.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/optimal.hpp"
#include "poinsot/solver/quasi_optimal.hpp"
#include "poinsot/solver/solver.hpp"

namespace {

namespace solver = poinsot::solver;
using solver::BoundaryConditions;
using solver::Quat;
using solver::Vec3;

constexpr int kCases = 1000;
constexpr int kQualityCases = 20000;
constexpr int kRepetitions = 9;
constexpr double kT_s = 60.0;
constexpr double kRootTargetUs = 4.0;
constexpr double kWholeTargetUs = 15.0;
constexpr double kOptimalTargetUs = 150.0;

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

/// Per case the least thread-CPU time of kRepetitions calls, taken in rounds over the whole set rather than back to
/// back: a slow spell of the shared host (seconds long, measured: one run's medians 25-45 % above the next's) then
/// costs one round of each case, not every repetition of the cases that fell into it.
template <class F>
std::vector<double> best_us_over_rounds(std::size_t count, F&& f) {
  std::vector<double> best(count, 1e300);
  for (int r = 0; r < kRepetitions; ++r) {
    for (std::size_t i = 0; i < count; ++i) {
      const double a = thread_cpu_us();
      f(i);
      best[i] = std::min(best[i], thread_cpu_us() - a);
    }
  }
  return best;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

const char* verdict(bool met) {
  return met ? "met" : "**not met**";
}

}  // namespace

int main() {
  // The distribution of the test sweeps and of bench_quasi_optimal: uniform attitudes, rates to 1.5 rad per
  // manoeuvre time.
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto quat = [&] { return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized(); };
  auto rate = [&]() -> Vec3 { return Vec3{n(rng), n(rng), n(rng)}.normalized() * (1.5 * u(rng)); };
  std::vector<BoundaryConditions> cases;
  cases.reserve(kCases);
  for (int i = 0; i < kCases; ++i) cases.push_back(BoundaryConditions{quat(), rate(), quat(), rate()});

  std::vector<double> root_us, whole_us, optimal_us, J_default(cases.size(), -1.0);
  solver::SolveOptions quasi;
  quasi.method = solver::Method::quasi_optimal;
  solver::SolveOptions optimal;
  optimal.method = solver::Method::optimal;
  std::vector<BoundaryConditions> quasi_cases;
  std::vector<solver::ManeuverSpec> quasi_specs, optimal_specs;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto law = solver::solve_quasi_optimal(cases[i]);
    if (law.ok()) J_default[i] = law.value().cost();
    const solver::ManeuverSpec spec = poinsot::test::to_spec(cases[i], kT_s);
    if (law.ok() && solver::solve(spec, quasi).ok()) {
      quasi_cases.push_back(cases[i]);
      quasi_specs.push_back(spec);
    }
    if (solver::solve(spec, optimal).ok()) optimal_specs.push_back(spec);
  }
  const int quasi_ok = static_cast<int>(quasi_cases.size());
  const int optimal_ok = static_cast<int>(optimal_specs.size());
  root_us = best_us_over_rounds(quasi_cases.size(),
                                [&](std::size_t i) { (void)solver::solve_quasi_optimal(quasi_cases[i]); });
  whole_us =
      best_us_over_rounds(quasi_specs.size(), [&](std::size_t i) { (void)solver::solve(quasi_specs[i], quasi); });
  optimal_us =
      best_us_over_rounds(optimal_specs.size(), [&](std::size_t i) { (void)solver::solve(optimal_specs[i], optimal); });

  std::printf("%d random cases (seed 20261216; uniform attitudes, rates to 1.5 rad per manoeuvre time, T = %g s);\n",
              kCases, kT_s);
  std::printf(
      "per case the best of %d thread-CPU times (in rounds over the set), then the median over the cases that method "
      "solves.\n\n",
      kRepetitions);
  std::printf("| target (issue 15) | median (µs) | p90 (µs) | cases | verdict |\n|---|---|---|---|---|\n");
  const double root_m = median(root_us), whole_m = median(whole_us), opt_m = median(optimal_us);
  std::printf("| quasi_optimal root finding ≤ %g µs | %.2f | %.2f | %d | %s |\n", kRootTargetUs, root_m,
              quantile(root_us, 0.9), quasi_ok, verdict(root_m <= kRootTargetUs));
  std::printf(
      "| quasi_optimal whole `solve()` (validation, root, profile, verification to 1e-9) ≤ %g µs | %.2f | %.2f "
      "| %d | %s |\n",
      kWholeTargetUs, whole_m, quantile(whole_us, 0.9), quasi_ok, verdict(whole_m <= kWholeTargetUs));
  std::printf("| optimal whole `solve()` ≤ %g µs | %.2f | %.2f | %d | %s |\n\n", kOptimalTargetUs, opt_m,
              quantile(optimal_us, 0.9), optimal_ok, verdict(opt_m <= kOptimalTargetUs));

  // Quality of a seeding: against every seed the search has (roots_wanted 0), on a set 20 times larger, since a
  // missed cheapest root is a rare event; the exhaustive search is the reference, not the default.
  std::vector<BoundaryConditions> quality_cases;
  quality_cases.reserve(kQualityCases);
  for (int i = 0; i < kQualityCases; ++i) quality_cases.push_back(BoundaryConditions{quat(), rate(), quat(), rate()});
  solver::QuasiOptimalOptions every_seed;
  every_seed.roots_wanted = 0;
  every_seed.max_seeds = 64;
  std::vector<double> J_every(quality_cases.size(), -1.0);
  for (std::size_t i = 0; i < quality_cases.size(); ++i) {
    const auto law = solver::solve_quasi_optimal(quality_cases[i], every_seed);
    if (law.ok()) J_every[i] = law.value().cost();
  }

  struct Variant {
    const char* name;
    int min_seeds;
    int roots_wanted;
  };
  const solver::QuasiOptimalOptions defaults{};
  const Variant variants[] = {{"the default", defaults.min_seeds, defaults.roots_wanted},
                              {"at least 8 seeds, 2 roots", 8, 2},
                              {"at least 4 seeds, 2 roots", 4, 2},
                              {"the first root, as a single-seed Newton", 1, 1},
                              {"every seed", 1, 0}};
  std::printf(
      "Root finding with other seedings. Time on the %d cases above; J against the exhaustive search (every seed, "
      "`roots_wanted` 0) on %d more cases of the same distribution, where \"higher J\" counts the cases whose "
      "cheapest root was missed and \"lost\" those with no root where the exhaustive search found one:\n\n",
      kCases, kQualityCases);
  std::printf(
      "| seeding | median (µs) | p90 (µs) | higher J | worst J excess | lost |\n"
      "|---|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    solver::QuasiOptimalOptions o;
    o.min_seeds = v.min_seeds;
    o.roots_wanted = v.roots_wanted;
    if (v.roots_wanted <= 0) o.max_seeds = every_seed.max_seeds;
    const std::vector<double> us = best_us_over_rounds(
        quasi_cases.size(), [&](std::size_t i) { (void)solver::solve_quasi_optimal(quasi_cases[i], o); });
    int higher = 0, lost = 0, solvable = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < quality_cases.size(); ++i) {
      if (J_every[i] < 0.0) continue;
      ++solvable;
      const auto law = solver::solve_quasi_optimal(quality_cases[i], o);
      if (!law.ok()) {
        ++lost;
        continue;
      }
      const double excess = law.value().cost() / J_every[i] - 1.0;
      if (excess > 1e-9) {
        ++higher;
        worst = std::max(worst, excess);
      }
    }
    std::printf("| %s (min_seeds %d, roots_wanted %d) | %.2f | %.2f | %d of %d | %+.1f %% | %d |\n", v.name,
                v.min_seeds, v.roots_wanted, median(us), quantile(us, 0.9), higher, solvable, worst * 100.0, lost);
  }
  return 0;
}
