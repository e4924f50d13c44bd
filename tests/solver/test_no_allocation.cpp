// Flight habit: no heap allocation inside solve() and Profile evaluation. The global allocator of this test
// binary counts calls; the count must not move across the solver calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC 12 inlines these replacements into gtest's `new TestClass` and then reports the free() of a pointer from
// operator new as a mismatched pair (with -fsanitize=thread at -O2): here operator new is malloc, so it matches.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace poinsot::solver {
namespace {

long allocations_during(auto&& fn) {
  const long before = g_allocations.load();
  fn();
  return g_allocations.load() - before;
}

TEST(NoAllocation, CounterSeesAllocations) {
  // Guards the guard: the counter must notice a real allocation.
  EXPECT_GE(allocations_during([] {
              void* volatile p = ::operator new(16);  // a direct call: not elidable like a new-expression
              ::operator delete(p);
            }),
            1);
}

TEST(NoAllocation, EveryMethodSolveAndEvaluate) {
  const ManeuverSpec paper = test::to_spec(test::paper_case(), 60.0);
  const ManeuverSpec precession =
      test::to_spec(regular_precession_case(test::paper_q0(), Quat{0.3, 0.2, 0.9, 0.1}.normalized(), 1.0, 2.0), 60.0);
  const ManeuverSpec plane =
      test::to_spec({test::paper_q0(), Vec3{0, 0, 0.2}, test::paper_q0() * exp_axis(2, 1.0), Vec3{0, 0, -0.1}}, 60.0);
  // 12 and 9 rad per manoeuvre time: the multiple-shooting path of optimal (and of auto).
  const ManeuverSpec fast = test::to_spec(
      {test::paper_q0(), Vec3{8.0, -6.0, 5.0}, test::paper_q0() * exp_axis(1, 2.0), Vec3{-3.0, 7.0, 4.0}}, 60.0);
  const ManeuverSpec bad = [&] {
    ManeuverSpec s = paper;
    s.T_s = -1.0;
    return s;
  }();
  for (const ManeuverSpec* spec : {&paper, &precession, &plane, &fast, &bad}) {
    for (Method m :
         {Method::auto_select, Method::eigenaxis, Method::regular_precession, Method::quasi_optimal, Method::optimal}) {
      double sink = 0.0;
      SolveReport report;
      const long n = allocations_during([&] {
        const Result<VerifiedProfile> r = solve(*spec, SolveOptions{.method = m}, &report);
        if (r.ok()) {
          for (int i = 0; i <= 10; ++i) sink += r->at(6.0 * i).eps.norm();
          const auto back = Profile::from_parameters(r->method(), r->T_s(), r->parameters());
          sink += back.ok() ? back->J() : 0.0;
        } else {
          sink += static_cast<double>(r.error().message().size());
        }
      });
      EXPECT_EQ(n, 0) << "method " << to_string(m);
      EXPECT_TRUE(std::isfinite(sink));
    }
  }
}

TEST(NoAllocation, VehicleTorqueLimitsAndMinimumT) {
  ManeuverSpec spec = test::to_spec(test::case_6_8(), 60.0);
  spec.vehicle = Vehicle{Mat3(Vec3(4853000.0, 23601000.0, 26278000.0).asDiagonal())};
  double sink = 0.0;
  for (Method m : {Method::auto_select, Method::optimal, Method::optimal_torque}) {
    const long n = allocations_during([&] {
      const Result<VerifiedProfile> r = solve(spec, SolveOptions{.method = m});
      if (r.ok()) {
        const TorqueSummary t = torque_summary(r.value(), *spec.vehicle);
        sink += t.J_torque + t.peak_norm_Nm;
        sink += check_limits(r.value(), &*spec.vehicle, ActuatorLimits{Vec3::Constant(1e3), 0.1, 0.01}).worst_ratio;
        if (const auto* law = std::get_if<TorqueLaw>(&r->law())) sink += law->parameters().values[0];
      } else {
        sink += static_cast<double>(r.error().message().size());
      }
    });
    EXPECT_EQ(n, 0) << "method " << to_string(m);
  }
  ManeuverSpec limited = spec;
  limited.actuator_limits.torque_Nm = Vec3::Constant(2000.0);
  limited.actuator_limits.rate_rad_s = 0.05;
  const long n = allocations_during([&] {
    const Result<VerifiedProfile> fixed = solve(limited);  // limit_exceeded or ok, either way without allocating
    sink += fixed.ok() ? fixed->J() : static_cast<double>(fixed.error().message().size());
    const Result<MinTResult> r = solve_min_T(limited, SolveOptions{.method = Method::optimal_torque});
    sink += r.ok() ? r->profile.T_s() : static_cast<double>(r.error().message().size());
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace poinsot::solver
