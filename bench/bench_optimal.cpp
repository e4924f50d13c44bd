// optimal next to quasi_optimal on the same cases in the same run: the shooting alone (solve_optimal), the whole
// solver::solve() call of each method, and per-case medians with the ratio printed after the benchmarks.
// Run: build/bin/bench_optimal (bench/README.md records the figures and the command).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <ctime>
#include <random>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace {

namespace solver = poinsot::solver;
using solver::BoundaryConditions;
using solver::Method;
using solver::Quat;
using solver::Vec3;

constexpr double kT_s = 60.0;
constexpr std::size_t kRandom = 32;

/// The paper's cases, then random manoeuvres: attitudes uniform, rates up to 1.5 rad per manoeuvre time.
const std::vector<BoundaryConditions>& cases() {
  static const std::vector<BoundaryConditions> all = [] {
    std::vector<BoundaryConditions> v{poinsot::test::paper_case(), poinsot::test::case_6_8(),
                                      poinsot::test::table6_case(180.0)};
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto quat = [&] { return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized(); };
    auto rate = [&] { return Vec3{n(rng), n(rng), n(rng)}.normalized() * (1.5 * u(rng)); };
    for (std::size_t i = 0; i < kRandom; ++i) v.push_back({quat(), rate(), quat(), rate()});
    return v;
  }();
  return all;
}

solver::SolveOptions with(Method m) {
  solver::SolveOptions o;
  o.method = m;
  return o;
}

void Shooting_Paper(benchmark::State& state) {
  const BoundaryConditions bc = poinsot::test::paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_optimal(bc));
}
BENCHMARK(Shooting_Paper)->Unit(benchmark::kMicrosecond);

void Solve_Paper(benchmark::State& state) {
  const solver::ManeuverSpec spec = poinsot::test::to_spec(poinsot::test::paper_case(), kT_s);
  const Method m = state.range(0) ? Method::optimal : Method::quasi_optimal;
  state.SetLabel(std::string(solver::to_string(m)));
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve(spec, with(m)));
}
BENCHMARK(Solve_Paper)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Every case once per iteration; the time per case is the reported time divided by the case count.
void Solve_AllCases(benchmark::State& state) {
  const Method m = state.range(0) ? Method::optimal : Method::quasi_optimal;
  state.SetLabel(std::string(solver::to_string(m)) + ", per iteration: all cases");
  std::vector<solver::ManeuverSpec> specs;
  for (const auto& bc : cases()) specs.push_back(poinsot::test::to_spec(bc, kT_s));
  for (auto _ : state) {
    for (const auto& s : specs) benchmark::DoNotOptimize(solver::solve(s, with(m)));
  }
  state.counters["cases"] = static_cast<double>(specs.size());
}
BENCHMARK(Solve_AllCases)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Median thread-CPU time of the whole solve() call per case (the machine is shared: wall time would measure the
// queue), and the ratio optimal / quasi_optimal on the cases both solve.
void per_case_summary() {
  constexpr int kRepeats = 21;
  std::vector<double> opt_all, quasi_all, ratios;
  int quasi_solved = 0, opt_solved = 0;
  std::printf("\n%-10s %14s %10s %14s %10s %8s\n", "case", "quasi J_nd", "quasi us", "optimal J_nd", "opt us", "ratio");
  for (std::size_t i = 0; i < cases().size(); ++i) {
    const solver::ManeuverSpec spec = poinsot::test::to_spec(cases()[i], kT_s);
    double med[2] = {0, 0}, J[2] = {0, 0};
    bool ok[2] = {false, false};
    for (int k = 0; k < 2; ++k) {
      const Method m = k ? Method::optimal : Method::quasi_optimal;
      std::vector<double> t;
      for (int r = 0; r < kRepeats; ++r) {
        const double t0 = thread_cpu_us();
        const auto res = solver::solve(spec, with(m));
        t.push_back(thread_cpu_us() - t0);
        ok[k] = res.ok();
        J[k] = res.ok() ? res->J_nd() : 0.0;
      }
      med[k] = median(t);
    }
    quasi_solved += ok[0];
    opt_solved += ok[1];
    if (ok[0]) quasi_all.push_back(med[0]);
    if (ok[1]) opt_all.push_back(med[1]);
    if (ok[0] && ok[1]) ratios.push_back(med[1] / med[0]);
    const char* name = i == 0 ? "paper" : i == 1 ? "6.8" : i == 2 ? "T6_180" : "random";
    std::printf("%-10s %14.5f %10.1f %14.5f %10.1f %8s\n", name, J[0], med[0], J[1], med[1],
                ok[0] && ok[1] ? (std::to_string(med[1] / med[0]).substr(0, 5) + "x").c_str() : "-");
  }
  std::printf("\nsolved: quasi_optimal %d/%zu, optimal %d/%zu\n", quasi_solved, cases().size(), opt_solved,
              cases().size());
  std::printf("median whole-call CPU time: quasi_optimal %.1f us (solved cases), optimal %.1f us\n", median(quasi_all),
              median(opt_all));
  std::printf("median per-case ratio optimal / quasi_optimal: %.1fx\n", median(ratios));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  per_case_summary();
  return 0;
}
