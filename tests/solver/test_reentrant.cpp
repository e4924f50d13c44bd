// The solver is re-entrant (solver.hpp, "Threading"): a planner with several workers calls solve() from several
// threads at once. Each thread here solves the whole set of requests, starting at a different one so that different
// methods overlap, and every result must carry the same bits as the serial run. Under TSan (label unit:
// scripts/sanitize.sh tsan) this is also the proof that no call touches state another call writes.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

struct Case {
  std::string name;
  ManeuverSpec spec;
  Method method;
};

// Answers must not depend on the clock: the wall-clock guards are lifted (under TSan with every thread busy a hard
// case may outlast the 10 s default), so only the bounded iteration counts decide.
SolveOptions untimed(Method m) {
  SolveOptions o;
  o.method = m;
  o.optimal.time_budget_s = 1e6;
  o.optimal_torque.time_budget_s = 1e6;
  o.optimal_torque.kinematic.time_budget_s = 1e6;
  return o;
}

std::vector<Case> cases() {
  const ManeuverSpec paper = test::to_spec(test::paper_case(), 60.0);
  const ManeuverSpec table6 = test::to_spec(test::table6_case(120.0), 60.0);
  const ManeuverSpec no_root = test::to_spec(test::case_6_8(), 60.0);  // quasi_optimal: no_root (NOTES.md §4)
  // 12 and 9 rad per manoeuvre time: optimal's multiple-shooting path.
  const ManeuverSpec fast = test::to_spec(
      {test::paper_q0(), Vec3{8.0, -6.0, 5.0}, test::paper_q0() * exp_axis(1, 2.0), Vec3{-3.0, 7.0, 4.0}}, 60.0);
  ManeuverSpec bad = paper;
  bad.T_s = -1.0;
  // With an inertia (the paper's task 1, kg·m²): feedforward torque, optimal_torque, auto judged by ∫|M|².
  const auto with_inertia = [](ManeuverSpec s) {
    s.vehicle = Vehicle{Mat3(Vec3(0.9869, 1.1843, 0.7895).asDiagonal())};
    return s;
  };
  std::vector<Case> out;
  for (Method m : {Method::quasi_optimal, Method::optimal, Method::auto_select}) {
    const std::string n(to_string(m));
    out.push_back({"paper/" + n, paper, m});
    out.push_back({"table6-120deg/" + n, table6, m});
    out.push_back({"6.8/" + n, no_root, m});
    out.push_back({"fast/" + n, fast, m});
    out.push_back({"paper+inertia/" + n, with_inertia(paper), m});
    out.push_back({"6.8+inertia/" + n, with_inertia(no_root), m});
  }
  out.push_back({"paper+inertia/optimal_torque", with_inertia(paper), Method::optimal_torque});
  out.push_back({"bad-T/auto", bad, Method::auto_select});
  return out;
}

// Every bit a consumer can see: the candidates tried, then the code, or the method, T, J, residual, the compact law
// and the state at 9 times.
std::vector<std::uint64_t> solved_bits(const Case& c) {
  SolveReport report;  // the caller's: never shared
  const Result<VerifiedProfile> r = solve(c.spec, untimed(c.method), &report);
  std::vector<std::uint64_t> f;
  const auto put = [&](double x) { f.push_back(std::bit_cast<std::uint64_t>(x)); };
  for (int i = 0; i < report.candidate_count; ++i) {
    const SolveCandidate& k = report.candidates[static_cast<std::size_t>(i)];
    f.push_back(static_cast<std::uint64_t>(k.method) * 1000U + (k.ok ? 0U : static_cast<std::uint64_t>(k.code) + 1U));
    put(k.J_nd);
  }
  f.push_back(r.ok() ? 1U : 0U);
  if (!r.ok()) {
    f.push_back(static_cast<std::uint64_t>(r.error().code()));
    return f;
  }
  f.push_back(static_cast<std::uint64_t>(r->method()));
  for (double x : {r->T_s(), r->J_nd(), r->bc_residual(), r->peak_eps_rad_s2(), r->peak_w_rad_s()}) put(x);
  const LawParameters p = r->parameters();
  for (std::size_t i = 0; i < p.count; ++i) put(p.values[i]);
  for (int i = 0; i <= 8; ++i) {
    const KinematicState s = r->at_nd(i / 8.0);
    for (double x : {s.q.w(), s.q.x(), s.q.y(), s.q.z()}) put(x);
    for (int k = 0; k < 3; ++k) {
      put(s.w[k]);
      put(s.eps[k]);
    }
  }
  return f;
}

TEST(Reentrant, ConcurrentSolvesGiveTheSerialBits) {
  const std::vector<Case> set = cases();
  std::vector<std::vector<std::uint64_t>> serial;
  serial.reserve(set.size());
  for (const Case& c : set) serial.push_back(solved_bits(c));

  // The serial answers are the solver's real ones, not a shared failure: the paper's costs and codes.
  const auto serial_of = [&](const std::string& name) {
    for (const Case& c : set) {
      if (c.name == name) return solve(c.spec, untimed(c.method));
    }
    return Result<VerifiedProfile>(Error(ErrorCode::bad_request, "no such case"));
  };
  const auto quasi = serial_of("paper/quasi_optimal");
  ASSERT_TRUE(quasi.ok());
  EXPECT_NEAR(quasi->J_nd(), 0.47967, 1e-5);  // §9, ΛT from the axis (9.1)
  const auto optimal = serial_of("paper/optimal");
  ASSERT_TRUE(optimal.ok());
  EXPECT_NEAR(optimal->J_nd(), 0.47813, 5e-6);
  const auto root = serial_of("6.8/quasi_optimal");
  ASSERT_FALSE(root.ok());
  EXPECT_EQ(root.error().code(), ErrorCode::no_root);
  const auto torque = serial_of("paper+inertia/optimal_torque");
  ASSERT_TRUE(torque.ok()) << torque.error().message();
  EXPECT_EQ(torque->method(), Method::optimal_torque);
  const auto bad = serial_of("bad-T/auto");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), ErrorCode::bad_duration);

  // More threads than cores, each through the whole set twice from its own starting case, all released at once.
  constexpr int kThreads = 4;
  constexpr int kRounds = 2;
  struct Answer {
    std::size_t i = 0;
    std::vector<std::uint64_t> bits;
  };
  std::vector<std::vector<Answer>> got(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::vector<Answer>& mine = got[static_cast<std::size_t>(t)];
      mine.resize(set.size() * kRounds);
      start.arrive_and_wait();
      for (std::size_t k = 0; k < mine.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t) * set.size() / kThreads) % set.size();
        mine[k] = {i, solved_bits(set[i])};
      }
    });
  }
  for (std::thread& th : threads) th.join();
  int compared = 0;
  for (int t = 0; t < kThreads; ++t) {
    for (const Answer& a : got[static_cast<std::size_t>(t)]) {
      EXPECT_EQ(a.bits, serial[a.i]) << "thread " << t << ", case " << set[a.i].name;
      ++compared;
    }
  }
  EXPECT_EQ(compared, kThreads * kRounds * static_cast<int>(set.size()));
}

}  // namespace
}  // namespace poinsot::solver
