// The quasi-optimal law (§7–9): the paper's numbers, the exact special cases it must reproduce, properties on
// random manoeuvres, and a fixed-seed sweep. Expected values are the printed ones (with NOTES.md's corrections);
// where the lowest root beats a printed value the test asserts it lies between the printed J_modified and the
// printed classical optimum.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

// Counts heap allocations while armed: solve_quasi_optimal() and solve() promise none. GCC cannot see that the
// replaced operator new below is malloc-backed, and flags every delete in the file as mismatched.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace poinsot::solver {
namespace {

using test::to_spec;
constexpr double kPi = std::numbers::pi;

ConicalLaw quasi(const BoundaryConditions& bc, QuasiOptimalReport* report = nullptr) {
  const Result<ConicalLaw> r = solve_quasi_optimal(bc, {}, report);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message().data());
  return r.ok() ? r.value() : ConicalLaw{};
}

/// Attitudes compared sign-free: q and −q are one attitude.
double attitude_gap(const Quat& a, const Quat& b) {
  return std::min((a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(), (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff());
}

Quat random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized();
}

Vec3 random_rate(std::mt19937_64& rng, double max_norm) {
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vec3{n(rng), n(rng), n(rng)}.normalized() * (max_norm * u(rng));
}

/// Uniform random attitudes (so the angle between them runs to 180°, mostly large) and rates up to 1.5 rad per
/// manoeuvre time: the distribution of NOTES.md's study.
BoundaryConditions random_case(std::mt19937_64& rng) {
  return {random_unit(rng), random_rate(rng, 1.5), random_unit(rng), random_rate(rng, 1.5)};
}

SolveOptions quasi_only() {
  SolveOptions o;
  o.method = Method::quasi_optimal;
  return o;
}

// --- Paper §9: boundary conditions (6.6)–(6.7) -----------------------------------------------------------------

TEST(QuasiOptimalPaper, ModifiedCostOfSection9) {
  // 0.4797 printed; 0.47967 with ΛT reconstructed from the axis (9.1), 0.47941 with the printed ΛT (NOTES.md §4).
  QuasiOptimalReport report;
  const ConicalLaw law = quasi(test::paper_case(), &report);
  EXPECT_NEAR(law.cost(), 0.47967, 1e-5);
  EXPECT_NEAR(law.cost(), 0.4797, 5e-5);
  EXPECT_NEAR(quasi(test::paper_case_printed()).cost(), 0.47941, 1e-5);
  EXPECT_EQ(report.roots_found, 2);  // the other root has J = 0.48100
  EXPECT_FALSE(report.family);
}

TEST(QuasiOptimalPaper, ConstantsOfSection9UpToSymmetry) {
  ConicalLaw law = quasi(test::paper_case());
  // B → −B with Γ → Γ + π is the same motion; the paper's constants have B'(0) = c5 < 0.
  if (law.c[4] > 0.0) {
    for (int i : {0, 2, 4}) law.c[i] = -law.c[i];
    law.c[7] += kPi;
  }
  law.c[7] = std::remainder(law.c[7], 2.0 * kPi);
  EXPECT_NEAR(law.alpha1, -0.0421, 2e-4);
  EXPECT_NEAR(law.alpha2, -0.2226, 2e-4);
  EXPECT_NEAR(law.c[0], 3.2902, 1e-3);
  EXPECT_NEAR(law.c[1], -1.4856, 2e-4);  // printed −1.4885 is a typo (NOTES.md §5)
  EXPECT_NEAR(law.c[2], 2.2113, 1e-3);
  EXPECT_NEAR(law.c[3], -1.45, 5e-3);
  EXPECT_NEAR(law.c[4], -0.4156, 2e-4);
  EXPECT_EQ(law.c[5], 0.0);
  EXPECT_NEAR(law.c[6], -0.2221, 2e-4);
  EXPECT_NEAR(law.c[7], -0.9216, 2e-4);

  // The printed constants themselves, flown as a law, trace the same trajectory to their 4 digits.
  ConicalLaw printed;
  printed.q0 = test::paper_q0();
  printed.alpha1 = -0.0421;
  printed.alpha2 = -0.2226;
  printed.c = {3.2902, -1.4856, 2.2113, -1.45, -0.4156, 0.0, -0.2221, -0.9216};
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.125 * k;
    const KinematicState a = law.at(t), b = printed.at(t);
    EXPECT_LT(attitude_gap(a.q, b.q), 2e-3) << "t = " << t;
    EXPECT_LT((a.w - b.w).norm(), 3e-3) << "t = " << t;
    EXPECT_LT((a.eps - b.eps).norm(), 2e-2) << "t = " << t;
  }
  EXPECT_NEAR(printed.cost(), law.cost(), 2e-3);
}

// Tables 1 and 2 were evaluated from the paper's rounded constants (c4 = −1.45 to 3 digits, and c2 = −1.4885 as
// printed): flown as a law, those constants give the printed rows to about one unit of the 4th decimal. The exact
// root differs from them by what that rounding moves: up to 3e-4 in ω3 and 8e-4 in ε3.
ConicalLaw printed_section9_law() {
  ConicalLaw law;
  law.q0 = test::paper_q0();
  law.alpha1 = -0.0421;
  law.alpha2 = -0.2226;
  law.c = {3.2902, -1.4885, 2.2113, -1.45, -0.4156, 0.0, -0.2221, -0.9216};
  return law;
}

void expect_table1_row(const ConicalLaw& law, double q_tol, double w_tol) {
  const KinematicState s = law.at(0.5);
  const Quat q = s.q.w() < 0.0 ? Quat(-s.q.coeffs()) : s.q;
  EXPECT_NEAR(q.w(), 0.8099, q_tol);
  EXPECT_NEAR(q.x(), 0.3627, q_tol);
  EXPECT_NEAR(q.y(), -0.3756, q_tol);
  EXPECT_NEAR(q.z(), 0.2673, q_tol);
  EXPECT_NEAR(s.w.x(), -0.0488, w_tol);
  EXPECT_NEAR(s.w.y(), -0.0098, w_tol);
  EXPECT_NEAR(s.w.z(), -0.4938, w_tol);
}

void expect_table2_row(const ConicalLaw& law, double tol) {
  // ε3(1) printed +0.1024 is a sign typo (NOTES.md §5).
  const double expected[3][3] = {{-0.9647, 0.7634, -0.4932}, {-0.3103, 0.1687, -0.2847}, {0.5350, -0.0220, -0.1024}};
  const double times[3] = {0.0, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    const Vec3 eps = law.at(times[i]).eps;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eps[k], expected[i][k], tol) << "t = " << times[i] << ", eps" << k + 1;
  }
}

TEST(QuasiOptimalPaper, Table1ModifiedRowAtHalfTime) {
  expect_table1_row(quasi(test::paper_case()), 1e-4, 3e-4);
  expect_table1_row(printed_section9_law(), 1e-4, 1e-4);
}

TEST(QuasiOptimalPaper, Table2ModifiedRow) {
  expect_table2_row(quasi(test::paper_case()), 1e-3);
  expect_table2_row(printed_section9_law(), 1.5e-4);
}

TEST(QuasiOptimalPaper, Table6ModifiedCosts) {
  // To the printed 5 decimals; at 30° and 150° the reconstruction gives 0.525087 and 56.520894, 1.3 and 3.4 units
  // of the last printed digit away, hence the allowance of 1.5 units plus 1e-6 relative.
  const double angles[] = {30.0, 60.0, 90.0, 150.0};
  const double printed[] = {0.52510, 4.63724, 15.32882, 56.52086};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(quasi(test::table6_case(angles[i])).cost(), printed[i], 1.5e-5 + 1e-6 * printed[i])
        << "phi = " << angles[i];
  }
}

TEST(QuasiOptimalPaper, Table6HalfTurnLowestRootBeatsPrinted) {
  // At 180° the lowest root lies on the circle of axes where the decomposition degenerates (NOTES.md: 87.376).
  const double J = quasi(test::table6_case(180.0)).cost();
  EXPECT_LE(J, 87.51533);
  EXPECT_GE(J, 86.78094);
  EXPECT_NEAR(J, 87.376, 1e-3);
  // Approaching 180° the regular root runs continuously into it.
  EXPECT_NEAR(quasi(test::table6_case(179.999)).cost(), J, 5e-3);
}

TEST(QuasiOptimalPaper, Table7RestAtTheEndIsAFamily) {
  // ωT = 0 leaves one consistency equation: J is minimised over the curve of roots, and lands between the
  // printed J_modified (a point of the family) and the printed classical optimum.
  const double angles[] = {90.0, 120.0, 150.0, 180.0};
  const double modified[] = {24.28745, 45.19513, 72.77169, 107.40843};
  const double classical[] = {24.25074, 45.17597, 72.66431, 106.71186};
  for (int i = 0; i < 4; ++i) {
    QuasiOptimalReport report;
    const double J = quasi(test::table7_case(angles[i]), &report).cost();
    EXPECT_TRUE(report.family);
    EXPECT_LE(J, modified[i]) << "phi = " << angles[i];
    EXPECT_GE(J, classical[i]) << "phi = " << angles[i];
  }
}

TEST(QuasiOptimalPaper, Case68HasNoRoot) {
  const Result<ConicalLaw> r = solve_quasi_optimal(test::case_6_8());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::no_root);
  EXPECT_FALSE(r.error().message().empty());
  const Result<VerifiedProfile> p = solve(to_spec(test::case_6_8(), 1.0), quasi_only());
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code(), ErrorCode::no_root);
  EXPECT_FALSE(is_rejection(p.error().code()));
}

// --- Exact special cases ---------------------------------------------------------------------------------------

void expect_same_motion(const ConicalLaw& a, const ConicalLaw& b, double tol) {
  for (int k = 0; k <= 16; ++k) {
    const double t = 0.0625 * k;
    const KinematicState x = a.at(t), y = b.at(t);
    EXPECT_LT(attitude_gap(x.q, y.q), tol) << "t = " << t;
    EXPECT_LT((x.w - y.w).norm(), tol) << "t = " << t;
    EXPECT_LT((x.eps - y.eps).norm(), tol) << "t = " << t;
  }
}

TEST(QuasiOptimalExact, ReproducesThePlaneRotation) {
  const Quat q0 = Quat{0.6, -0.2, 0.7, 0.3}.normalized();
  const Vec3 e = Vec3{0.3, -0.5, 0.8}.normalized();
  for (const double phi : {0.4, 1.7, 3.0}) {
    for (const auto& [a, b] : {std::pair{0.3, -0.2}, std::pair{0.0, 0.9}, std::pair{1.2, 0.4}}) {
      const BoundaryConditions bc{q0, a * e, q0 * exp_unit(e, phi), b * e};
      const double J_exact = std::min(eigenaxis_cost(a, b, phi), eigenaxis_cost(a, b, phi - 2.0 * kPi));
      const ConicalLaw law = quasi(bc);
      EXPECT_NEAR(law.cost(), J_exact, 1e-9 * (1.0 + J_exact)) << "phi " << phi << " a " << a << " b " << b;
      const Result<ConicalLaw> exact = solve_eigenaxis(bc);
      ASSERT_TRUE(exact.ok());
      expect_same_motion(law, exact.value(), 1e-8);
    }
  }
}

TEST(QuasiOptimalExact, RestToRestIsThePlaneRotation) {
  const Quat q0 = Quat{0.2, 0.4, -0.1, 0.9}.normalized();
  const Vec3 e = Vec3{-0.6, 0.1, 0.2}.normalized();
  const BoundaryConditions bc{q0, Vec3::Zero(), q0 * exp_unit(e, 2.0), Vec3::Zero()};
  QuasiOptimalReport report;
  EXPECT_NEAR(quasi(bc, &report).cost(), eigenaxis_cost(0.0, 0.0, 2.0), 1e-10);
  EXPECT_TRUE(report.family);
}

TEST(QuasiOptimalExact, ReproducesTheRegularPrecession) {
  const Quat q0 = Quat{0.7, 0.1, -0.4, 0.5}.normalized();
  const Quat Q = Quat{0.9, 0.3, 0.2, -0.25}.normalized();
  for (const auto& [beta, gamma] : {std::pair{0.8, 0.5}, std::pair{0.5, -1.1}, std::pair{1.3, 0.9}}) {
    const BoundaryConditions bc = regular_precession_case(q0, Q, beta, gamma);
    const ConicalLaw law = quasi(bc);
    EXPECT_NEAR(law.cost(), beta * beta * gamma * gamma, 1e-9) << "beta " << beta << " gamma " << gamma;
    const Result<ConicalLaw> exact = solve_regular_precession(bc);
    ASSERT_TRUE(exact.ok());
    expect_same_motion(law, exact.value(), 1e-8);
  }
}

// --- Properties on random manoeuvres ---------------------------------------------------------------------------

class QuasiOptimalRandom : public ::testing::Test {
 protected:
  static constexpr int kCases = 40;
  template <class F>
  void for_each_solved(F&& check) {
    std::mt19937_64 rng(20260601);
    int solved = 0;
    for (int i = 0; solved < kCases && i < 20 * kCases; ++i) {
      const BoundaryConditions bc = random_case(rng);
      const Result<VerifiedProfile> p = solve(to_spec(bc, 1.0), quasi_only());
      if (!p.ok()) continue;
      ++solved;
      check(bc, p.value(), std::get<ConicalLaw>(p.value().law()));
    }
    EXPECT_EQ(solved, kCases);
  }
};

TEST_F(QuasiOptimalRandom, VerifiesIndependently) {
  for_each_solved([](const BoundaryConditions& bc, const VerifiedProfile& p, const ConicalLaw&) {
    EXPECT_LE(check_boundary(p, bc).max(), 1e-9);
    EXPECT_LE(p.bc_residual(), 1e-9);
    for (int k = 0; k <= 10; ++k) EXPECT_NEAR(p.at_nd(0.1 * k).q.norm(), 1.0, 1e-12);
  });
}

TEST_F(QuasiOptimalRandom, AccelerationIsTheRateDerivative) {
  for_each_solved([](const BoundaryConditions&, const Profile&, const ConicalLaw& law) {
    constexpr double h = 1e-5;
    for (int k = 0; k < 7; ++k) {
      const double t = 0.05 + 0.15 * k;
      const Vec3 fd = (law.at(t + h).w - law.at(t - h).w) / (2.0 * h);
      EXPECT_LT((fd - law.at(t).eps).norm(), 1e-6 * (1.0 + law.at(t).eps.norm())) << "t = " << t;
    }
  });
}

TEST_F(QuasiOptimalRandom, CostIsTheIntegralOfEpsSquared) {
  for_each_solved([](const BoundaryConditions&, const Profile& p, const ConicalLaw& law) {
    // Composite Simpson on |ε(t)|² from the vector ε itself, not from (8.7).
    constexpr int n = 2000;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      sum += w * law.at(static_cast<double>(i) / n).eps.squaredNorm();
    }
    const double quadrature = sum / (3.0 * n);
    EXPECT_NEAR(law.cost(), quadrature, 1e-9 * (1.0 + quadrature));
    EXPECT_DOUBLE_EQ(p.J_nd(), law.cost());
  });
}

TEST_F(QuasiOptimalRandom, ScalesWithDuration) {
  for_each_solved([](const BoundaryConditions& bc, const Profile& p, const ConicalLaw&) {
    const Result<VerifiedProfile> slow = solve(to_spec(bc, 60.0), quasi_only());
    ASSERT_TRUE(slow.ok());
    EXPECT_NEAR(slow.value().J_nd(), p.J_nd(), 1e-9 * (1.0 + p.J_nd()));
    EXPECT_NEAR(slow.value().J() * 60.0 * 60.0 * 60.0, p.J_nd(), 1e-9 * (1.0 + p.J_nd()));
    const KinematicState a = slow.value().at(30.0), b = p.at_nd(0.5);
    EXPECT_LT(attitude_gap(a.q, b.q), 1e-9);
    EXPECT_LT((a.w * 60.0 - b.w).norm(), 1e-9);
  });
}

TEST_F(QuasiOptimalRandom, QuaternionSignsChangeNothing) {
  for_each_solved([](const BoundaryConditions& bc, const Profile& p, const ConicalLaw&) {
    for (const auto& [s0, sT] : {std::pair{-1.0, 1.0}, std::pair{1.0, -1.0}, std::pair{-1.0, -1.0}}) {
      BoundaryConditions flipped = bc;
      flipped.q0.coeffs() *= s0;
      flipped.qT.coeffs() *= sT;
      const Result<VerifiedProfile> f = solve(to_spec(flipped, 1.0), quasi_only());
      ASSERT_TRUE(f.ok());
      EXPECT_NEAR(f.value().J_nd(), p.J_nd(), 1e-9 * (1.0 + p.J_nd()));
    }
  });
}

TEST(QuasiOptimalAllocation, SolveDoesNotAllocate) {
  // The counter itself works.
  g_allocations = 0;
  g_count_allocations = true;
  ::operator delete(::operator new(16));  // a new-expression could be elided; a direct call cannot
  g_count_allocations = false;
  ASSERT_EQ(g_allocations.load(), 1);

  std::mt19937_64 rng(7);
  BoundaryConditions cases[4] = {test::paper_case(), test::table7_case(120.0), test::case_6_8(), random_case(rng)};
  for (const BoundaryConditions& bc : cases) {
    g_allocations = 0;
    g_count_allocations = true;
    const Result<ConicalLaw> r = solve_quasi_optimal(bc);
    const Result<VerifiedProfile> p = solve(to_spec(bc, 10.0), quasi_only());
    g_count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0);
    EXPECT_EQ(r.ok(), p.ok());
  }
}

// --- Sweep -----------------------------------------------------------------------------------------------------

TEST(QuasiOptimalSweep, ThousandRandomManoeuvres) {
  constexpr int kCases = 1000;
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> duration(0.5, 300.0);
  int ok = 0, no_root = 0, other = 0, families = 0;
  double worst_residual = 0.0;
  for (int i = 0; i < kCases; ++i) {
    BoundaryConditions bc = random_case(rng);
    if (i % 50 == 0) bc.wT = Vec3::Zero();  // exercise the family branch too
    const double T = duration(rng);
    const Result<VerifiedProfile> p = solve(to_spec(bc, T), quasi_only());
    if (p.ok()) {
      ++ok;
      const double r = check_boundary(p.value(), bc).max();
      worst_residual = std::max(worst_residual, r);
      EXPECT_LE(r, 1e-9) << "case " << i;
      EXPECT_TRUE(std::isfinite(p.value().J()));
      families += i % 50 == 0;
    } else if (p.error().code() == ErrorCode::no_root) {
      ++no_root;
    } else {
      ++other;
      ADD_FAILURE() << "case " << i << ": " << to_string(p.error().code()) << ": " << p.error().message();
    }
  }
  std::printf(
      "[ sweep    ] %d random manoeuvres: %d solved (%.1f%%; NOTES.md: ~86%%), %d no_root, %d other; "
      "%d of them ωT = 0 families; worst boundary residual %.2g\n",
      kCases, ok, 100.0 * ok / kCases, no_root, other, families, worst_residual);
  EXPECT_EQ(other, 0);
  EXPECT_GT(ok, kCases * 3 / 4);
}

// --- The search for the lowest root ----------------------------------------------------------------------------

// Random case 329 of bench_solver_targets' seed: the first 12 seeds find one root of a pair (J 138.57); the other,
// cheaper one (J 115.81) only the 19th seed reaches. An odd count of roots means the other of a pair was missed,
// so the search goes on past max_seeds.
TEST(QuasiOptimalSearch, AnOddRootCountKeepsSeedingUntilThePairIsFound) {
  const BoundaryConditions bc{
      Quat{-0.39702227786100547, -0.58159735105668442, -0.33359985950769383, -0.62676069265897116},
      Vec3{0.52953700657533609, 0.59337930893949975, 0.4729512747268611},
      Quat{-0.83421428165807587, 0.29366262233315527, -0.1085629663331682, -0.45394149277528956},
      Vec3{1.3600509456869168, 0.20804539075945172, 0.36762532730858599}};
  QuasiOptimalReport report;
  const Result<ConicalLaw> law = solve_quasi_optimal(bc, {}, &report);
  ASSERT_TRUE(law.ok()) << law.error().message();
  QuasiOptimalOptions twelve_seeds;  // the same seeds up to max_seeds, without the pairing rule
  twelve_seeds.min_seeds = twelve_seeds.max_seeds;
  twelve_seeds.roots_wanted = 1;
  const Result<ConicalLaw> first_twelve = solve_quasi_optimal(bc, twelve_seeds);
  ASSERT_TRUE(first_twelve.ok()) << first_twelve.error().message();
  QuasiOptimalOptions every_seed;
  every_seed.roots_wanted = 0;
  every_seed.max_seeds = 64;
  const Result<ConicalLaw> exhaustive = solve_quasi_optimal(bc, every_seed);
  ASSERT_TRUE(exhaustive.ok()) << exhaustive.error().message();

  EXPECT_EQ(report.roots_found, 2);
  EXPECT_GT(report.seeds_tried, QuasiOptimalOptions{}.max_seeds);
  EXPECT_NEAR(first_twelve->cost(), 138.5663749, 1e-6);
  EXPECT_NEAR(law->cost(), 115.8075432, 1e-6);
  EXPECT_NEAR(law->cost(), exhaustive->cost(), 1e-9 * exhaustive->cost());
  EXPECT_LE(check_boundary(Profile(Method::quasi_optimal, 1.0, law.value()), bc).max(), 1e-9);
}

// The default stops early (a pair of roots after min_seeds seeds, runs abandoned once their Newton step lands on
// a known root); measured on 20,000 cases it misses the cheapest root in 0.07 % (bench/RESULTS.md), on this
// set in 3 of 509. It must agree with the exhaustive search but for at most 1 %, and never be cheaper than it.
TEST(QuasiOptimalSearch, TheDefaultFindsTheExhaustiveSearchsLowestRoot) {
  constexpr int kCases = 600;
  std::mt19937_64 rng(20261217);
  QuasiOptimalOptions every_seed;
  every_seed.roots_wanted = 0;
  every_seed.max_seeds = 64;
  int solvable = 0, missed = 0, lost = 0;
  for (int i = 0; i < kCases; ++i) {
    const BoundaryConditions bc = random_case(rng);
    const Result<ConicalLaw> exhaustive = solve_quasi_optimal(bc, every_seed);
    if (!exhaustive.ok()) continue;
    ++solvable;
    const Result<ConicalLaw> law = solve_quasi_optimal(bc);
    if (!law.ok()) {
      ++lost;
      continue;
    }
    EXPECT_GE(law->cost(), exhaustive->cost() * (1.0 - 1e-9)) << "case " << i;
    missed += law->cost() > exhaustive->cost() * (1.0 + 1e-9);
  }
  std::printf("[ search   ] %d solvable cases: the default missed the lowest root in %d, lost %d\n", solvable, missed,
              lost);
  EXPECT_GT(solvable, kCases * 3 / 4);
  EXPECT_LE(missed + lost, solvable / 100);
}

}  // namespace
}  // namespace poinsot::solver
