// Method `optimal`: the Pontryagin boundary-value problem (§4, §6) by shooting.
//
// Reference values are the paper's classical columns. Where our verified extremal (terminal residuals ~1e-15, first
// integral constant to ~1e-15) differs from a printed digit, the tolerance says by how much and the comment why.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

// The wall-clock budget is a product safeguard; a test's answer must not depend on how fast or loaded the machine
// is (sanitizer builds run ~10x slower), so tests give it a minute and let the iteration caps bound the work.
OptimalOptions untimed() {
  OptimalOptions o;
  o.time_budget_s = 60.0;
  return o;
}
SolveOptions optimal_untimed() {
  SolveOptions o{.method = Method::optimal};
  o.optimal = untimed();
  return o;
}

ExtremalLaw solved(const BoundaryConditions& bc, OptimalReport* rep = nullptr) {
  const Result<ExtremalLaw> r = solve_optimal(bc, untimed(), rep);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.value() : ExtremalLaw{};
}

Quat random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized();
}

Vec3 random_vector(std::mt19937_64& rng, double max_norm) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vec3{n(rng), n(rng), n(rng)}.normalized() * (max_norm * u(rng));
}

/// Angles to 180°, rates to 1.5 rad per manoeuvre time: the sweep of the solver-core issue.
BoundaryConditions random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0.0, std::numbers::pi);
  const Quat q0 = random_unit(rng);
  const Vec3 axis = random_vector(rng, 1.0).normalized();
  return {q0, random_vector(rng, 1.5), q0 * exp_unit(axis, angle(rng)), random_vector(rng, 1.5)};
}

void expect_near_vec(const Vec3& v, const Vec3& want, double tol, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(v[i], want[i], tol) << what << "[" << i << "]";
}

// ---- The paper's case (6.6)–(6.7) ------------------------------------------------------------------------------

TEST(Optimal, PaperCaseCost) {
  OptimalReport rep;
  const ExtremalLaw law = solved(test::paper_case(), &rep);
  EXPECT_NEAR(law.J, 0.4782, 1e-4);     // §9, printed 0.4782 (NOTES.md: matches the reconstructed ΛT, 0.47813)
  EXPECT_NEAR(law.J, 0.47813, 5e-6);    // NOTES.md §2, ΛT reconstructed from the axis (9.1)
  EXPECT_LE(rep.newton_iterations, 4);  // NOTES.md: 3 Newton steps from the eigen-axis guess
  EXPECT_LE(rep.residual, 1e-12);
  EXPECT_LE(rep.first_integral_drift, 1e-12);
  EXPECT_NEAR(solved(test::paper_case_printed()).J, 0.47787, 5e-6);
}

TEST(Optimal, PaperTable1BoundaryValueRow) {
  const KinematicState m = solved(test::paper_case()).at(0.5);
  // λ and ω1, ω2 to the printed digits (ω1 with the sign typo corrected, NOTES.md §5).
  EXPECT_NEAR(m.q.w(), 0.8096, 6e-5);
  EXPECT_NEAR(m.q.x(), 0.3625, 6e-5);
  EXPECT_NEAR(m.q.y(), -0.3768, 6e-5);
  EXPECT_NEAR(m.q.z(), 0.2668, 6e-5);
  EXPECT_NEAR(m.w.x(), -0.0502, 6e-5);
  EXPECT_NEAR(m.w.y(), -0.0114, 6e-5);
  // Printed −0.4937; the verified extremal gives −0.49351 (−0.49350 with the printed ΛT): 2e-4 off, like the
  // paper's end-point accelerations below, a limit of the paper's integrator rather than of the boundary data.
  EXPECT_NEAR(m.w.z(), -0.4937, 2.5e-4);
}

TEST(Optimal, PaperTable2BoundaryValueRow) {
  const ExtremalLaw law = solved(test::paper_case());
  // Mid-manoeuvre values agree to the printed digits; at the end points the printed ε3 are 8e-4 off (−0.4892 vs
  // −0.48835 at t = 0, −0.0985 vs −0.09932 at t = 1) and ε2(0) 9e-5, with either ΛT, while J and every mid value
  // match: the same end-point pattern as Table 4 for (6.8).
  const Vec3 e0 = law.at(0.0).eps, e5 = law.at(0.5).eps, e1 = law.at(1.0).eps;
  EXPECT_NEAR(e0.x(), -0.9854, 6e-5);
  EXPECT_NEAR(e0.y(), 0.7259, 1e-4);  // 0.72581
  EXPECT_NEAR(e0.z(), -0.4892, 1e-3);
  EXPECT_NEAR(e5.x(), -0.2917, 6e-5);
  EXPECT_NEAR(e5.y(), 0.2087, 6e-5);
  EXPECT_NEAR(e5.z(), -0.2878, 6e-5);
  EXPECT_NEAR(e1.x(), 0.5077, 6e-5);
  EXPECT_NEAR(e1.y(), -0.1272, 6e-5);
  EXPECT_NEAR(e1.z(), -0.0985, 1e-3);
}

// ---- (6.8): no quasi-optimal root, the optimum still exists ----------------------------------------------------

TEST(Optimal, Case68Tables3And4) {
  const ExtremalLaw law = solved(test::case_6_8());
  const KinematicState m = law.at(0.5);
  // Table 3 is printed to 5 digits; the boundary data (6.8) only to 5, so agreement is to ~2e-4.
  expect_near_vec(m.q.vec(), Vec3{0.41434, -0.35808, 0.2758}, 2e-4, "lambda(0.5)");  // λ3 typo 0.28583
  EXPECT_NEAR(m.q.w(), 0.78995, 2e-4);
  expect_near_vec(m.w, Vec3{0.32168, -0.01522, -0.52451}, 2.5e-4, "w(0.5)");
  expect_near_vec(m.eps, Vec3{-0.06733, 0.52385, 0.10458}, 3e-5, "eps(0.5)");
  expect_near_vec(law.at(0.0).eps, Vec3{0.26547, 0.38677, -1.00250}, 1e-3, "eps(0)");
  expect_near_vec(law.at(1.0).eps, Vec3{-0.43888, 0.74958, 1.18404}, 1e-3, "eps(1)");
}

// ---- Tables 6 and 7: J_classical ------------------------------------------------------------------------------
// The end attitudes are rotations about the printed 5-digit axis (9.1); that rounding alone moves J by about
// 1e-5 relative (dJ/dφ ≈ 55 at 180°), so "printed digits" is asserted as 3e-5 relative.

struct TableCase {
  double phi_deg;
  double J;
};

TEST(Optimal, Table6ClassicalColumn) {
  for (const TableCase& c : {TableCase{30, 0.52385}, {60, 4.63277}, {90, 15.31437}, {150, 56.39081}, {180, 86.78094}}) {
    const double J = solved(test::table6_case(c.phi_deg)).J;
    EXPECT_NEAR(J, c.J, 3e-5 * c.J) << c.phi_deg << "°";
    std::printf("Table 6 %5.1f°: J = %.5f (printed %.5f, %+.1e relative)\n", c.phi_deg, J, c.J, J / c.J - 1.0);
  }
}

TEST(Optimal, Table7ClassicalColumn) {
  for (const TableCase& c : {TableCase{90, 24.25074}, {120, 45.17597}, {150, 72.66431}, {180, 106.71186}}) {
    const double J = solved(test::table7_case(c.phi_deg)).J;
    EXPECT_NEAR(J, c.J, 3e-5 * c.J) << c.phi_deg << "°";
    std::printf("Table 7 %5.1f°: J = %.5f (printed %.5f, %+.1e relative)\n", c.phi_deg, J, c.J, J / c.J - 1.0);
  }
}

// ---- Exact cases ----------------------------------------------------------------------------------------------

TEST(Optimal, ReproducesEigenaxisRotation) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.5, 1.5), angle(0.05, 3.1);
  for (int i = 0; i < 40; ++i) {
    const Quat q0 = random_unit(rng);
    const Vec3 e = random_vector(rng, 1.0).normalized();
    const double phi = angle(rng), a = u(rng), b = u(rng);
    const BoundaryConditions bc{q0, a * e, q0 * exp_unit(e, phi), b * e};
    const double want = std::min(eigenaxis_cost(a, b, phi), eigenaxis_cost(a, b, phi - 2.0 * std::numbers::pi));
    const ExtremalLaw law = solved(bc);
    EXPECT_NEAR(law.J, want, 1e-9 * std::max(1.0, want)) << "case " << i;
    // The motion stays on the axis: ω ∥ e throughout.
    for (double t : {0.25, 0.5, 0.75}) EXPECT_LE(law.at(t).w.cross(e).norm(), 1e-9) << "case " << i;
  }
}

TEST(Optimal, ReproducesRegularPrecession) {
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> u(0.2, 1.5);
  for (int i = 0; i < 30; ++i) {
    const double beta = u(rng), gamma = u(rng);
    const BoundaryConditions bc = regular_precession_case(random_unit(rng), random_unit(rng), beta, gamma);
    const ExtremalLaw law = solved(bc);
    EXPECT_NEAR(law.J, beta * beta * gamma * gamma, 1e-9) << "case " << i;
    // |ε| is constant on a regular precession (5.19).
    for (double t : {0.0, 0.3, 0.7, 1.0}) EXPECT_NEAR(law.at(t).eps.norm(), beta * gamma, 1e-9);
  }
}

// ---- Properties -----------------------------------------------------------------------------------------------

TEST(Optimal, JacobianMatchesDifferences) {
  const BoundaryConditions bc = test::paper_case();
  const ExtremalLaw law = solved(bc);
  const ShootingResidual r = shooting_residual(bc, law.eps0, law.c);
  ASSERT_TRUE(r.ok);
  EXPECT_LE(r.F.lpNorm<Eigen::Infinity>(), 1e-12);
  for (int j = 0; j < 6; ++j) {
    const double h = 1e-5;
    Vec3 e = law.eps0, c = law.c;
    (j < 3 ? e[j] : c[j - 3]) += h;
    const auto plus = shooting_residual(bc, e, c);
    (j < 3 ? e[j] : c[j - 3]) -= 2.0 * h;
    const auto minus = shooting_residual(bc, e, c);
    const Eigen::Matrix<double, 6, 1> fd = (plus.F - minus.F) / (2.0 * h);
    EXPECT_LE((fd - r.dF.col(j)).lpNorm<Eigen::Infinity>(), 1e-8) << "column " << j;
  }
}

TEST(Optimal, FirstIntegralAndIndependentIntegration) {
  std::mt19937_64 rng(41);
  for (int i = 0; i < 30; ++i) {
    const BoundaryConditions bc = random_case(rng);
    OptimalReport rep;
    const ExtremalLaw law = solved(bc, &rep);
    EXPECT_LE(rep.first_integral_drift, 1e-9);
    // at(t) against a classical RK4 run of the same extremal from t = 0 (h = 1/8192, error ~1e-12).
    const Vec3 i0 = law.first_integral(law.at(0.0));
    ExtremalState s{law.q0, law.w0, law.eps0};
    constexpr int n = 8192;
    for (int k = 1; k <= n; ++k) {
      s = extremal_rk4_step(s, law.c, 1.0 / n);
      if (k % 1024 == 0) {
        const KinematicState a = law.at(static_cast<double>(k) / n);
        EXPECT_LE(attitude_residual(a.q, s.q), 1e-9);
        EXPECT_LE((a.w - s.w).norm(), 1e-9);
        EXPECT_LE((a.eps - s.eps).norm(), 1e-9 * std::max(1.0, s.eps.norm()));
        EXPECT_LE((law.first_integral(a) - i0).norm(), 1e-9 * std::max(1.0, i0.norm()));
      }
    }
    // J by the series against Simpson on the same grid.
    double simpson = 0.0;
    constexpr int m = 512;
    for (int k = 0; k <= m; ++k) {
      const double w = (k == 0 || k == m) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      simpson += w * law.at(static_cast<double>(k) / m).eps.squaredNorm();
    }
    EXPECT_NEAR(law.J, simpson / (3.0 * m), 1e-8 * std::max(1.0, law.J));
  }
}

TEST(Optimal, ProfileRoundTripAndSolveVerifies) {
  const ManeuverSpec spec = test::to_spec(test::paper_case(), 60.0);
  const Result<VerifiedProfile> p = solve(spec, optimal_untimed());
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_EQ(p->method(), Method::optimal);
  EXPECT_NEAR(p->J_nd(), 0.47813, 5e-6);
  EXPECT_LE(p->bc_residual(), 1e-9);
  const Result<Profile> back = Profile::from_parameters(p->method(), p->T_s(), p->parameters());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->parameters().count, 13u);
  for (double t : {0.0, 7.0, 30.0, 59.0, 60.0}) {
    EXPECT_LE(attitude_residual(back->at(t).q, p->at(t).q), 1e-14);
    EXPECT_LE((back->at(t).eps - p->at(t).eps).norm(), 1e-15);
  }
}

TEST(Optimal, BoundedWorkIsACodedFailure) {
  OptimalOptions o;
  o.time_budget_s = 0.0;
  const Result<ExtremalLaw> late = solve_optimal(test::table6_case(150), o);
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().code(), ErrorCode::time_budget);

  OptimalOptions capped = untimed();
  capped.max_newton_iterations = 1;
  capped.max_continuation_steps = 2;
  capped.quasi_optimal_seed = false;
  const Result<ExtremalLaw> r = solve_optimal(test::table6_case(150), capped);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::iteration_limit);
}

TEST(Optimal, BothWaysRoundNear180) {
  // At 180° with rates along the axis the two ways round cost the same when the rates vanish, and the cheaper wins
  // otherwise: a rate along +e makes the +180° way cheaper than the −180° one, whatever the sign of ΛT.
  const Quat q0 = test::paper_q0();
  const Vec3 e = Vec3{0.3, -0.5, 0.8}.normalized();
  for (double sign : {1.0, -1.0}) {
    const BoundaryConditions bc{q0, 0.4 * sign * e, q0 * exp_unit(e, std::numbers::pi - 1e-3), 0.3 * sign * e};
    const double want = std::min(eigenaxis_cost(0.4 * sign, 0.3 * sign, std::numbers::pi - 1e-3),
                                 eigenaxis_cost(0.4 * sign, 0.3 * sign, -std::numbers::pi - 1e-3));
    EXPECT_NEAR(solved(bc).J, want, 1e-9 * want) << "sign " << sign;
  }
  // Rest to rest just short of 180°: the two ways cost nearly the same, both are solved and the shorter wins.
  const BoundaryConditions rest{q0, Vec3::Zero(), q0 * exp_unit(e, std::numbers::pi - 1e-3), Vec3::Zero()};
  OptimalReport rep;
  EXPECT_NEAR(solved(rest, &rep).J, eigenaxis_cost(0.0, 0.0, std::numbers::pi - 1e-3), 1e-9 * 120.0);
  EXPECT_EQ(rep.extremals_found, 2);
}

TEST(Optimal, FuzzFinding180DegreesAboutZ) {
  // fuzz/crashes/fuzz_solver-slow-optimal-180deg: exhausted the time budget before the winding seeds; the IPOPT
  // peer finds J_nd = 129.1258.
  const ManeuverSpec spec{Quat{-1, 0, 0, 0}, Vec3{-0.11214680435390384, -0.23031000783835054, 0}, Quat{0, 0, 0, -1},
                          Vec3::Zero(), 8.6839474270859967};
  const Result<VerifiedProfile> p = solve(spec, optimal_untimed());
  ASSERT_TRUE(p.ok()) << p.error().message();
  EXPECT_NEAR(p->J_nd(), 129.1258, 1e-4);
}

TEST(Optimal, RandomSweepConvergesAndBeatsQuasiOptimal) {
  std::mt19937_64 rng(2026);
  int converged = 0, compared = 0, worse = 0;
  constexpr int n = 300;
  for (int i = 0; i < n; ++i) {
    const BoundaryConditions bc = random_case(rng);
    const ManeuverSpec spec = test::to_spec(bc, 1.0);
    const Result<VerifiedProfile> opt = solve(spec, optimal_untimed());
    if (!opt.ok()) {
      ADD_FAILURE() << "case " << i << ": " << opt.error().message();
      continue;
    }
    ++converged;
    const Result<VerifiedProfile> quasi = solve(spec, SolveOptions{.method = Method::quasi_optimal});
    if (!quasi.ok()) continue;  // no root, or not available in this build
    ++compared;
    if (opt->J_nd() > quasi->J_nd() * (1.0 + 1e-9) + 1e-12) {
      ++worse;
      ADD_FAILURE() << "case " << i << ": optimal J " << opt->J_nd() << " above quasi_optimal " << quasi->J_nd();
    }
  }
  std::printf("optimal converged in %d/%d random cases; compared with quasi_optimal on %d, worse on %d\n", converged, n,
              compared, worse);
  EXPECT_EQ(converged, n);
}

}  // namespace
}  // namespace poinsot::solver

namespace poinsot::solver {
namespace {

// ---- Fast boundary rates: multiple shooting ----------------------------------------------------------------------

double planar_cost(double a, double b, double phi) {
  return 4.0 * (a * a + a * b + b * b) - 12.0 * phi * (a + b) + 12.0 * phi * phi;
}

TEST(OptimalFast, PlaneRotationAtFastRatesIsTheClosedForm) {
  // Rates along the eigen-axis, 12 and 8 rad per manoeuvre time (far above multiple_shooting_rate): the optimum is
  // the plane rotation (NOTES.md §3), the cheapest over the windings Φ + 2πk.
  const Quat q0 = test::paper_q0();
  const Vec3 e = Vec3{0.3, -0.5, 0.8}.normalized();
  const double phi = 1.2;
  const BoundaryConditions bc{q0, 12.0 * e, q0 * exp_unit(e, phi), 8.0 * e};
  double want = std::numeric_limits<double>::infinity();
  for (int k = -3; k <= 3; ++k) want = std::min(want, planar_cost(12.0, 8.0, phi + 2.0 * std::numbers::pi * k));
  OptimalReport rep;
  const ExtremalLaw law = solved(bc, &rep);
  EXPECT_GT(rep.multiple_shooting_seeds, 0);
  EXPECT_NEAR(law.J, want, 1e-9 * want);
  EXPECT_LE(rep.residual, 1e-9);
  EXPECT_LE(rep.first_integral_drift, 1e-9);
}

TEST(OptimalFast, RegularPrecessionAtFastRatesIsTheClosedForm) {
  // The exact regular precession (paper §5, NOTES.md §3) with β = 6, γ = 9: J = β²γ² = 2916. Built as the notes say.
  const Quat q0 = test::paper_q0();
  const Quat Q = exp_unit(Vec3{1.0, 2.0, -0.5}.normalized(), 0.7);
  const double beta = 6.0, gamma = 9.0;
  const Vec3 w0 = conj_sandwich(Q, Vec3{0.0, beta, gamma});
  const Vec3 wT = conj_sandwich(Q, Vec3{beta * std::sin(gamma), beta * std::cos(gamma), gamma});
  const Quat qT = q0 * Q.conjugate() * exp_unit(Vec3::UnitY(), beta) * exp_unit(Vec3::UnitZ(), gamma) * Q;
  const BoundaryConditions bc{q0, w0, qT, wT};
  const Result<ExtremalLaw> r = solve_optimal(bc, untimed());
  ASSERT_TRUE(r.ok()) << r.error().message();
  // The lowest extremal found is at most the precession's cost (another extremal may be cheaper still).
  EXPECT_LE(r->J, beta * beta * gamma * gamma * (1.0 + 1e-9));
  const Result<VerifiedProfile> exact =
      solve(test::to_spec(bc, 10.0), SolveOptions{.method = Method::regular_precession});
  ASSERT_TRUE(exact.ok()) << exact.error().message();
  EXPECT_NEAR(exact->J_nd(), beta * beta * gamma * gamma, 1e-9 * 2916.0);
}

// Angles to 180°, rates to `rate` rad per manoeuvre time, as `poinsot compare --rate-max` draws them.
BoundaryConditions random_fast_case(std::mt19937_64& rng, double rate) {
  std::uniform_real_distribution<double> angle(0.0, std::numbers::pi);
  const Quat q0 = random_unit(rng);
  const Vec3 axis = random_vector(rng, 1.0).normalized();
  return {q0, random_vector(rng, rate), q0 * exp_unit(axis, angle(rng)), random_vector(rng, rate)};
}

TEST(OptimalFast, FastSweepConvergesAndNeverLosesToTheClosedForm) {
  // 40 manoeuvres at rates to 15 rad per manoeuvre time (single shooting alone solved 75% of this band); the full
  // 1000-manoeuvre figures are in docs/accuracy.md.
  std::mt19937_64 rng(15);
  for (int i = 0; i < 40; ++i) {
    const BoundaryConditions bc = random_fast_case(rng, 15.0);
    const ManeuverSpec spec = test::to_spec(bc, 10.0);
    const Result<VerifiedProfile> opt = solve(spec, optimal_untimed());
    ASSERT_TRUE(opt.ok()) << "case " << i << ": " << opt.error().message();
    EXPECT_LE(opt->bc_residual(), 1e-9);
    const Result<VerifiedProfile> quasi = solve(spec, SolveOptions{.method = Method::quasi_optimal});
    if (quasi.ok()) {
      EXPECT_LE(opt->J_nd(), quasi->J_nd() * (1.0 + 1e-9)) << "case " << i;
    }
  }
}

TEST(OptimalFast, SameRequestSameBitsUnderLoad) {
  // The work is bounded by counts, not by the clock: a hard fast case solved on an idle machine and again with
  // every core busy gives the same bits.
  std::mt19937_64 rng(15);
  const BoundaryConditions bc = random_fast_case(rng, 15.0);
  const Result<ExtremalLaw> idle = solve_optimal(bc, untimed());
  ASSERT_TRUE(idle.ok()) << idle.error().message();
  const Result<ExtremalLaw> busy = test::with_every_core_busy([&] { return solve_optimal(bc, untimed()); });
  ASSERT_TRUE(busy.ok()) << busy.error().message();
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bits(idle->eps0[i]), bits(busy->eps0[i])) << "eps0[" << i << "]";
    EXPECT_EQ(bits(idle->c[i]), bits(busy->c[i])) << "c[" << i << "]";
  }
  EXPECT_EQ(bits(idle->J), bits(busy->J));
}

TEST(OptimalFast, WorkBudgetIsADeterministicCodedFailure) {
  std::mt19937_64 rng(15);
  const BoundaryConditions bc = random_fast_case(rng, 15.0);
  OptimalOptions o = untimed();
  o.max_taylor_steps = 50;
  OptimalReport rep;
  const Result<ExtremalLaw> r = solve_optimal(bc, o, &rep);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::iteration_limit);
  EXPECT_GE(rep.taylor_steps, 50);
}

// ---- auto --------------------------------------------------------------------------------------------------------

TEST(Auto, ReturnsTheCheaperOfTheClosedFormAndTheOptimum) {
  std::mt19937_64 rng(12);
  int both = 0;
  for (int i = 0; i < 60; ++i) {
    const ManeuverSpec spec = test::to_spec(random_fast_case(rng, 5.0), 10.0);
    SolveReport report;
    const Result<VerifiedProfile> a = solve(spec, SolveOptions{}, &report);
    const Result<VerifiedProfile> q = solve(spec, SolveOptions{.method = Method::quasi_optimal});
    const Result<VerifiedProfile> o = solve(spec, SolveOptions{.method = Method::optimal});
    ASSERT_TRUE(a.ok()) << "case " << i << ": " << a.error().message();
    ASSERT_TRUE(o.ok()) << "case " << i << ": " << o.error().message();
    const double want = q.ok() ? std::min(q->J_nd(), o->J_nd()) : o->J_nd();
    EXPECT_NEAR(a->J_nd(), want, 1e-9 * want) << "case " << i;
    ASSERT_EQ(report.candidate_count, 2);
    EXPECT_EQ(report.candidates[0].method, Method::quasi_optimal);
    EXPECT_EQ(report.candidates[0].ok, q.ok());
    EXPECT_EQ(report.candidates[1].method, Method::optimal);
    EXPECT_DOUBLE_EQ(report.candidates[1].J_nd, o->J_nd());
    both += q.ok();
  }
  EXPECT_GT(both, 20);  // the closed form had a root often enough for the comparison to mean something
}

TEST(Auto, AnExactCaseIsReturnedAlone) {
  const Quat q0 = test::paper_q0();
  const Vec3 e = Vec3{0.3, -0.5, 0.8}.normalized();
  const ManeuverSpec spec = test::to_spec(BoundaryConditions{q0, 0.4 * e, q0 * exp_unit(e, 1.0), 0.2 * e}, 10.0);
  SolveReport report;
  const Result<VerifiedProfile> a = solve(spec, SolveOptions{}, &report);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->method(), Method::eigenaxis);
  ASSERT_EQ(report.candidate_count, 1);
  EXPECT_EQ(report.warning_count, 0);
}

TEST(Validation, TypedQuaternionsAreNormalisedAndReported) {
  ManeuverSpec spec = test::to_spec(test::paper_case(), 60.0);
  spec.q0 = Quat{0.7071, 0.7071, 0.0, 0.0};  // norm 0.99999041
  SolveReport report;
  const Result<VerifiedProfile> r = solve(spec, SolveOptions{.method = Method::optimal}, &report);
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(report.warning_count, 1);
  EXPECT_EQ(report.warning(0), "q0 normalised from norm 0.99999041");
  spec.q0 = Quat{0.7071, 0.7071, 0.05, 0.0};  // norm 1.00124: beyond 1e-3
  const Result<VerifiedProfile> bad = solve(spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), ErrorCode::non_unit_quaternion);
}

}  // namespace
}  // namespace poinsot::solver
