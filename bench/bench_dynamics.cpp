// optimal_torque (the dynamic optimum, issue 11) next to optimal on the paper's cases with the paper's five
// inertias, the whole solver::solve() call with the torque summary, and the minimum-T search.
// Run: build/bin/bench_dynamics --benchmark_min_time=0.3 (bench/README.md records the figures and the command).
#include <benchmark/benchmark.h>

#include <array>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace {

namespace solver = poinsot::solver;
using solver::Method;
using solver::Vec3;

// Inertias of the paper's tasks 1–5 (NOTES.md §6), in kg·m² for a body of that shape.
const std::array<Vec3, 5> kTask{Vec3{0.9869, 1.1843, 0.7895}, Vec3{0.9506, 1.3308, 0.5704},
                                Vec3{0.2358, 1.1466, 1.2766}, Vec3{0.1967, 1.2168, 1.2168},
                                Vec3{0.9116, 1.3674, 0.5470}};

solver::ManeuverSpec spec(int bc, int task) {
  solver::ManeuverSpec s =
      poinsot::test::to_spec(bc == 0 ? poinsot::test::paper_case() : poinsot::test::case_6_8(), 60.0);
  s.vehicle = solver::Vehicle{solver::Mat3(kTask[static_cast<std::size_t>(task)].asDiagonal() * 1e4)};
  return s;
}

// Arguments: boundary conditions (0: (6.6)–(6.7), 1: (6.8)), task 0..4.
void OptimalTorque_Shooting(benchmark::State& state) {
  const solver::BoundaryConditions bc = state.range(0) == 0 ? poinsot::test::paper_case() : poinsot::test::case_6_8();
  const solver::Mat3 I = kTask[static_cast<std::size_t>(state.range(1))].asDiagonal();
  const solver::Mat3 In = I / (I.trace() / 3.0);
  for (auto _ : state) benchmark::DoNotOptimize(solver::solve_optimal_torque(bc, In));
}
BENCHMARK(OptimalTorque_Shooting)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// solve() with the method given, plus the torque summary every answer with a vehicle carries.
void Solve_WithVehicle(benchmark::State& state) {
  const solver::ManeuverSpec s = spec(0, static_cast<int>(state.range(1)));
  const Method m = state.range(0) == 0   ? Method::optimal
                   : state.range(0) == 1 ? Method::optimal_torque
                                         : Method::auto_select;
  state.SetLabel(std::string(solver::to_string(m)));
  for (auto _ : state) {
    const auto r = solver::solve(s, solver::SolveOptions{.method = m});
    if (r.ok()) benchmark::DoNotOptimize(solver::torque_summary(r.value(), *s.vehicle));
  }
}
BENCHMARK(Solve_WithVehicle)
    ->ArgsProduct({{0, 1, 2}, {0, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// Minimum T, rest to rest by 90° about the paper's axis, torque limit per axis; arg: 0 optimal, 1 optimal_torque.
void MinT_TorqueLimit(benchmark::State& state) {
  solver::ManeuverSpec s = spec(0, 2);
  s.w0_rad_s = Vec3::Zero();
  s.wT_rad_s = Vec3::Zero();
  s.qT = poinsot::test::paper_end_attitude(90.0);
  s.actuator_limits.torque_Nm = Vec3::Constant(5.0);
  s.actuator_limits.rate_rad_s = 0.05;
  const Method m = state.range(0) ? Method::optimal_torque : Method::optimal;
  state.SetLabel(std::string(solver::to_string(m)));
  int solves = 0;
  for (auto _ : state) {
    const auto r = solver::solve_min_T(s, solver::SolveOptions{.method = m});
    if (r.ok()) solves = r->solves;
    benchmark::DoNotOptimize(r);
  }
  state.counters["solves"] = solves;
}
BENCHMARK(MinT_TorqueLimit)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
