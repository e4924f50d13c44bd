// Solver vs IPOPT: time per solve and J of Poinsot's methods next to a generic collocation optimiser, same cases.
//
// First prints a Markdown table (one row per case, median thread-CPU time per solve), then runs Google Benchmark over
// the same cases for the authoritative per-solve times. bench/run_solver_bench.sh turns both into bench/RESULTS.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bench_cases.hpp"
#include "peer.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::bench {
namespace {

using solver::Method;

constexpr double kT_s = 60.0;  // physical duration; every J below is J·T³ (dimensionless)

struct MethodOutcome {
  bool ok = false;
  std::string status;
  double J_nd = 0.0;
  double us = 0.0;
};

// Thread CPU time, not wall time: the machine is shared, and a preempted solve says nothing about the solver.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double median_us(F&& f, int min_reps, double min_total_s) {
  std::vector<double> t;
  double total = 0.0;
  while (static_cast<int>(t.size()) < min_reps || total < min_total_s) {
    const double a = thread_cpu_s();
    f();
    const double dt = thread_cpu_s() - a;
    t.push_back(dt * 1e6);
    total += dt;
    if (t.size() >= 100000) break;
  }
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

solver::SolveOptions options_for(Method m) {
  return solver::SolveOptions{.method = m};
}

MethodOutcome run_method(const BenchCase& c, Method m) {
  const solver::ManeuverSpec spec = test::to_spec(c.bc, kT_s);
  const solver::SolveOptions opt = options_for(m);
  MethodOutcome out;
  const solver::Result<solver::VerifiedProfile> r = solver::solve(spec, opt);
  out.ok = r.ok();
  out.status = r.ok() ? "ok" : std::string(solver::to_string(r.error().code()));
  if (r.ok()) out.J_nd = r->J_nd();
  out.us = median_us([&] { benchmark::DoNotOptimize(solver::solve(spec, opt)); }, 5, 0.02);
  return out;
}

std::vector<BenchCase> all_cases() {
  std::vector<BenchCase> cases{paper_bench_case()};
  for (BenchCase& c : random_bench_cases()) cases.push_back(std::move(c));
  return cases;
}

std::string pct(double a, double b) {  // (a − b)/b in %; tiny gaps in scientific notation, not as "-0.00%"
  char buf[32];
  const double p = 100.0 * (a - b) / b;
  std::snprintf(buf, sizeof buf, std::abs(p) < 0.005 ? "%+.1e%%" : "%+.2f%%", p);
  return buf;
}

std::string j_cell(const MethodOutcome& m) {
  if (!m.ok) return m.status;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", m.J_nd);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void print_table(const std::vector<BenchCase>& cases) {
  IpoptPeer peer;
  std::printf(
      "| case | IPOPT J | IPOPT ms | iters | quasi_optimal J | µs | vs IPOPT | eigenaxis J | optimal J | µs "
      "| vs IPOPT |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> peer_us, quasi_us, opt_us, quasi_gap, opt_gap, quasi_vs_opt;
  int peer_ok = 0, quasi_ok = 0, opt_ok = 0, eig_ok = 0;
  for (const BenchCase& c : cases) {
    const PeerResult p = peer.solve(c.bc);
    const double p_us = median_us([&] { benchmark::DoNotOptimize(peer.solve(c.bc)); }, 3, 0.2);
    const MethodOutcome q = run_method(c, Method::quasi_optimal);
    const MethodOutcome e = run_method(c, Method::eigenaxis);
    const MethodOutcome o = run_method(c, Method::optimal);
    peer_ok += p.ok;
    quasi_ok += q.ok;
    opt_ok += o.ok;
    eig_ok += e.ok;
    peer_us.push_back(p_us);
    if (q.ok) quasi_us.push_back(q.us);
    if (o.ok) opt_us.push_back(o.us);
    if (p.ok && q.ok) quasi_gap.push_back(100.0 * (q.J_nd - p.J_nd) / p.J_nd);
    if (p.ok && o.ok) opt_gap.push_back(100.0 * (o.J_nd - p.J_nd) / p.J_nd);
    if (o.ok && q.ok) quasi_vs_opt.push_back(100.0 * (q.J_nd - o.J_nd) / o.J_nd);
    std::printf("| %s | %s%.5f | %.1f | %d | %s | %.1f | %s | %s | %s | %.1f | %s |\n", c.name.c_str(),
                p.ok ? "" : "FAILED ", p.J_nd, p_us / 1e3, p.iterations, j_cell(q).c_str(), q.us,
                (p.ok && q.ok) ? pct(q.J_nd, p.J_nd).c_str() : "–", j_cell(e).c_str(), j_cell(o).c_str(), o.us,
                (p.ok && o.ok) ? pct(o.J_nd, p.J_nd).c_str() : "–");
  }
  const auto n = static_cast<int>(cases.size());
  std::printf(
      "\nSolved: IPOPT %d/%d, quasi_optimal %d/%d, eigenaxis %d/%d (applies to the plane_* cases only), "
      "optimal %d/%d.\n",
      peer_ok, n, quasi_ok, n, eig_ok, n, opt_ok, n);
  std::printf("Median time per solve: IPOPT %.1f ms; quasi_optimal %.1f µs (solved cases); optimal %.1f µs.\n",
              median(peer_us) / 1e3, median(quasi_us), median(opt_us));
  if (!quasi_us.empty()) std::printf("IPOPT/quasi_optimal median time: %.0f×.\n", median(peer_us) / median(quasi_us));
  if (!opt_us.empty()) std::printf("IPOPT/optimal median time: %.0f×.\n", median(peer_us) / median(opt_us));
  if (!quasi_gap.empty()) {
    std::printf("quasi_optimal J above IPOPT: median %.2f%%, max %.2f%% (%zu cases).\n", median(quasi_gap),
                *std::max_element(quasi_gap.begin(), quasi_gap.end()), quasi_gap.size());
  }
  if (!opt_gap.empty()) {
    std::printf("optimal J vs IPOPT: median %+.2e%%, range [%+.2e%%, %+.2e%%] (%zu cases).\n", median(opt_gap),
                *std::min_element(opt_gap.begin(), opt_gap.end()), *std::max_element(opt_gap.begin(), opt_gap.end()),
                opt_gap.size());
  }
  if (!quasi_vs_opt.empty()) {
    std::printf("quasi_optimal J above optimal: median %.2f%%, max %.2f%% (%zu cases).\n", median(quasi_vs_opt),
                *std::max_element(quasi_vs_opt.begin(), quasi_vs_opt.end()), quasi_vs_opt.size());
  }
  std::fflush(stdout);
}

enum class Set { paper, random, plane };

const std::vector<BenchCase>& cases_of(Set set) {
  static const std::vector<BenchCase> all = all_cases();
  static const std::vector<BenchCase> paper{all.front()};
  static const std::vector<BenchCase> random(all.begin() + 1, all.end());
  static const std::vector<BenchCase> plane = [] {
    std::vector<BenchCase> p;
    std::copy_if(random.begin(), random.end(), std::back_inserter(p), [](const BenchCase& c) { return c.eigenaxis; });
    return p;
  }();
  switch (set) {
    case Set::paper:
      return paper;
    case Set::random:
      return random;
    case Set::plane:
      break;
  }
  return plane;
}

// Both cycle through the set, one solve per iteration: the reported time is the mean per solve over the set.
void ipopt_peer(benchmark::State& st, Set set) {
  const std::vector<BenchCase>& cs = cases_of(set);
  IpoptPeer peer;
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : st) benchmark::DoNotOptimize(peer.solve(cs[i++ % cs.size()].bc));
}

void poinsot_solve(benchmark::State& st, Method m, Set set) {
  std::vector<solver::ManeuverSpec> specs;
  for (const BenchCase& c : cases_of(set)) specs.push_back(test::to_spec(c.bc, kT_s));
  const solver::SolveOptions opt = options_for(m);
  std::size_t i = 0;
  for ([[maybe_unused]] auto _ : st) benchmark::DoNotOptimize(solver::solve(specs[i++ % specs.size()], opt));
}

// Static registration (not RegisterBenchmark at run time): the macros keep the registered pointer, which also
// keeps clang-analyzer from reporting benchmark's own allocation as a leak.
// The case names are stringised, and clang-format's "a / b" would keep the spaces.
// clang-format off
BENCHMARK_CAPTURE(ipopt_peer, paper, Set::paper)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(poinsot_solve, quasi_optimal/paper, Method::quasi_optimal, Set::paper)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(poinsot_solve, optimal/paper, Method::optimal, Set::paper)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ipopt_peer, random_set, Set::random)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(poinsot_solve, quasi_optimal/random_set, Method::quasi_optimal, Set::random)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(poinsot_solve, optimal/random_set, Method::optimal, Set::random)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ipopt_peer, plane_set, Set::plane)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(poinsot_solve, eigenaxis/plane_set, Method::eigenaxis, Set::plane)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(poinsot_solve, quasi_optimal/plane_set, Method::quasi_optimal, Set::plane)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(poinsot_solve, optimal/plane_set, Method::optimal, Set::plane)->Unit(benchmark::kMicrosecond);
// clang-format on

}  // namespace
}  // namespace poinsot::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  bool table = true;
  bool benchmarks = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--table-only") benchmarks = false;
    if (a == "--no-table") table = false;
  }
  if (table) poinsot::bench::print_table(poinsot::bench::all_cases());
  if (benchmarks) {
    std::printf("\n<!-- google-benchmark -->\n");
    std::fflush(stdout);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  return 0;
}
