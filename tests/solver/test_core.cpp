// Quaternion conventions, validation codes, the exact special cases and the independent verification.
// Expected numbers come from closed forms (NOTES.md §3) and from the paper's conventions (NOTES.md §1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

using test::to_spec;
constexpr double kPi = std::numbers::pi;

Quat random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized();
}

// --- Conventions ------------------------------------------------------------------------------------------------

TEST(Quaternion, HamiltonProductAndScalarFirst) {
  // i1 ∘ i2 = i3 (Hamilton), and components are stored scalar-first at every interface.
  const Quat i1{0, 1, 0, 0}, i2{0, 0, 1, 0};
  const Quat p = i1 * i2;
  EXPECT_DOUBLE_EQ(p.w(), 0.0);
  EXPECT_DOUBLE_EQ(p.z(), 1.0);
  const auto a = to_wxyz(Quat{0.1, 0.2, 0.3, 0.4});
  EXPECT_DOUBLE_EQ(a[0], 0.1);
  EXPECT_DOUBLE_EQ(a[3], 0.4);
}

TEST(Quaternion, BodyRateKinematics) {
  // 2Λ' = Λ∘ω with ω in body axes: a constant body rate ω gives Λ(t) = Λ0 ∘ exp{ω t/2} (right multiplication).
  const Quat q0 = Quat{0.9, 0.1, -0.3, 0.2}.normalized();
  const Vec3 w{0.3, -0.2, 0.5};
  Quat q = q0;
  const int n = 2000;
  const double h = 1.0 / n;
  for (int i = 0; i < n; ++i) {  // explicit midpoint on the definition itself
    const Eigen::Vector4d k = kinematics_rate(q, w);
    const Quat mid{q.w() + 0.5 * h * k[0], q.x() + 0.5 * h * k[1], q.y() + 0.5 * h * k[2], q.z() + 0.5 * h * k[3]};
    const Eigen::Vector4d km = kinematics_rate(mid, w);
    q = Quat{q.w() + h * km[0], q.x() + h * km[1], q.y() + h * km[2], q.z() + h * km[3]};
  }
  const Quat expected = q0 * exp_unit(w.normalized(), w.norm());
  EXPECT_LT(attitude_residual(q.normalized(), expected), 1e-6);
}

TEST(Quaternion, ErrorAngleIsSignFree) {
  const Quat a = exp_unit(Vec3::UnitX(), 0.3);
  EXPECT_NEAR(attitude_error_angle_rad(a, Quat{1, 0, 0, 0}), 0.3, 1e-15);
  const Quat minus_a{-a.w(), -a.x(), -a.y(), -a.z()};
  EXPECT_NEAR(attitude_error_angle_rad(minus_a, Quat{1, 0, 0, 0}), 0.3, 1e-15);
  EXPECT_NEAR(attitude_residual(a, minus_a), 0.0, 1e-16);
}

TEST(ConicalLaw, CoefficientsMatchEndValuesAndSlopes) {
  const auto c = conical_coefficients(1.3, -0.4, 0.7, 0.2, -2.1, 0.5, -0.9);
  const ConicalAngles a0 = conical_angles(c, 0.0), a1 = conical_angles(c, 1.0);
  EXPECT_NEAR(a0.B, 0.0, 1e-15);
  EXPECT_NEAR(a1.B, 1.3, 1e-14);
  EXPECT_NEAR(a0.B1, -0.4, 1e-15);
  EXPECT_NEAR(a1.B1, 0.7, 1e-14);
  EXPECT_NEAR(a0.G, 0.2, 1e-15);
  EXPECT_NEAR(a1.G, -2.1, 1e-14);
  EXPECT_NEAR(a0.G1, 0.5, 1e-15);
  EXPECT_NEAR(a1.G1, -0.9, 1e-14);
}

TEST(ConicalLaw, ConeFrameDecompositionRoundTrips) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Quat Q = random_unit(rng);
    const ConeFrameAngles f = decompose_cone_frame(Q);
    const Quat back = exp_axis(2, f.delta) * exp_axis(1, f.alpha2) * exp_axis(0, f.alpha1);
    EXPECT_LT(attitude_residual(back, Q), 1e-12);
  }
}

TEST(ConicalLaw, AccelerationIsTheDerivativeOfTheRateAndCostIsExact) {
  ConicalLaw law;
  law.q0 = Quat{0.8, 0.2, -0.4, 0.4}.normalized();
  law.alpha1 = 0.3;
  law.alpha2 = -0.7;
  law.c = {3.1, -1.4, 2.2, -1.45, -0.41, 0.0, -0.22, -0.92};
  for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    const double h = 1e-6;
    const Vec3 fd = (law.at(t + h).w - law.at(t - h).w) / (2 * h);
    EXPECT_LT((fd - law.at(t).eps).norm(), 1e-8) << "t = " << t;
    EXPECT_NEAR(law.at(t).eps.squaredNorm(), law.eps_sq(t), 1e-12);  // (8.7)
  }
  double simpson = 0.0;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    simpson += w * law.at(static_cast<double>(i) / n).eps.squaredNorm();
  }
  EXPECT_NEAR(law.cost(), simpson / (3.0 * n), 1e-10);
}

// --- Validation: every rejection code --------------------------------------------------------------------------

ManeuverSpec good_spec() {
  return to_spec(test::paper_case(), 60.0);
}

TEST(Validation, AcceptsAndNormalisesNearlyUnitQuaternions) {
  ManeuverSpec s = good_spec();
  s.q0.coeffs() *= 1.0 + 5e-7;
  const auto r = validate(s);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->q0.norm(), 1.0, 1e-15);
}

TEST(Validation, RejectionCodes) {
  struct Case {
    const char* what;
    void (*mutate)(ManeuverSpec&);
    ErrorCode code;
  };
  const Case cases[] = {
      {"NaN in q0", [](ManeuverSpec& s) { s.q0.x() = std::nan(""); }, ErrorCode::non_finite},
      {"Inf in wT", [](ManeuverSpec& s) { s.wT_rad_s.y() = INFINITY; }, ErrorCode::non_finite},
      {"NaN T", [](ManeuverSpec& s) { s.T_s = std::nan(""); }, ErrorCode::non_finite},
      {"non-unit qT", [](ManeuverSpec& s) { s.qT.coeffs() *= 1.01; }, ErrorCode::non_unit_quaternion},
      {"zero quaternion",
       [](ManeuverSpec& s) {
         s.q0 = Quat{0, 0, 0, 0};
       },
       ErrorCode::non_unit_quaternion},
      {"T = 0", [](ManeuverSpec& s) { s.T_s = 0.0; }, ErrorCode::bad_duration},
      {"T < 0", [](ManeuverSpec& s) { s.T_s = -5.0; }, ErrorCode::bad_duration},
      {"T huge", [](ManeuverSpec& s) { s.T_s = 1e9; }, ErrorCode::bad_duration},
      {"rate too high",
       [](ManeuverSpec& s) {
         s.w0_rad_s = {20.0, 0, 0};
       },
       ErrorCode::rate_out_of_bounds},
      {"rate x T too high",
       [](ManeuverSpec& s) {
         s.wT_rad_s = {0, 0, 1.0};
       },
       ErrorCode::rate_out_of_bounds},
  };
  for (const Case& c : cases) {
    ManeuverSpec s = good_spec();
    c.mutate(s);
    const auto r = validate(s);
    ASSERT_FALSE(r.ok()) << c.what;
    EXPECT_EQ(r.error().code(), c.code) << c.what << ": " << r.error().message();
    EXPECT_TRUE(is_rejection(r.error().code()));
    EXPECT_FALSE(r.error().message().empty());
    const auto solved = solve(s);
    ASSERT_FALSE(solved.ok());
    EXPECT_EQ(solved.error().code(), c.code) << c.what;
  }
}

TEST(Validation, MethodNamesRoundTrip) {
  for (Method m :
       {Method::auto_select, Method::eigenaxis, Method::regular_precession, Method::quasi_optimal, Method::optimal}) {
    EXPECT_EQ(method_from_string(to_string(m)), m);
  }
  EXPECT_FALSE(method_from_string("newton").has_value());
}

// --- Eigen-axis: closed form (NOTES.md §3) ---------------------------------------------------------------------

BoundaryConditions eigenaxis_case(const Quat& q0, const Vec3& e, double phi, double a, double b) {
  return {q0, a * e, q0 * exp_unit(e, phi), b * e};
}

TEST(Eigenaxis, ReproducesTheClosedFormCost) {
  const Vec3 e = Vec3{1.0, -2.0, 0.5}.normalized();
  const Quat q0 = test::paper_q0();
  for (auto [phi, a, b] : {std::tuple{1.2, 0.3, -0.4}, {2.5, 0.0, 0.0}, {0.4, 1.0, 0.2}, {3.0, -0.5, 1.1}}) {
    const auto bc = eigenaxis_case(q0, e, phi, a, b);
    const auto r = solve(to_spec(bc, 1.0), SolveOptions{.method = Method::eigenaxis});
    ASSERT_TRUE(r.ok()) << r.error().message();
    const double expected = std::min(eigenaxis_cost(a, b, phi), eigenaxis_cost(a, b, phi - 2 * kPi));
    EXPECT_NEAR(r->J_nd(), expected, 1e-12 * (1 + expected));
    EXPECT_LT(r->bc_residual(), 1e-9);
    // Rest to rest: J = 12 Φ² (NOTES.md §3 with a = b = 0).
    if (a == 0.0 && b == 0.0) {
      EXPECT_NEAR(r->J_nd(), 12 * phi * phi, 1e-12);
    }
    // The attitude stays on the great circle about e: Λ(t) = Λ0 ∘ exp{e θ(t)/2}.
    const KinematicState mid = r->at_nd(0.5);
    const Quat rel = q0.conjugate() * mid.q;
    EXPECT_LT(rel.vec().cross(e).norm(), 1e-12);
  }
}

TEST(Eigenaxis, TakesTheCheaperWayRoundNear180Degrees) {
  // 200° about e equals −160°: the cheaper rest-to-rest rotation is 160°, J = 12 (160°)².
  const Vec3 e = Vec3::UnitY();
  const auto bc = eigenaxis_case(Quat::Identity(), e, test::deg(200), 0.0, 0.0);
  const auto r = solve(to_spec(bc, 10.0), SolveOptions{.method = Method::eigenaxis});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->J_nd(), 12 * std::pow(test::deg(160), 2), 1e-10);
}

TEST(Eigenaxis, NotApplicableOffAxis) {
  const auto r = solve(to_spec(test::paper_case(), 1.0), SolveOptions{.method = Method::eigenaxis});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::not_applicable);
  EXPECT_FALSE(is_rejection(r.error().code()));
}

// --- Regular precession (paper §5): J = β²γ² ------------------------------------------------------------------

TEST(RegularPrecession, ReproducesConstructedCases) {
  std::mt19937_64 rng(11);
  for (auto [beta, gamma] : {std::pair{1.0, 2.0}, {0.4, -1.3}, {2.0, 0.7}, {-0.8, 1.9}}) {
    const Quat q0 = random_unit(rng), Q = random_unit(rng);
    const auto bc = regular_precession_case(q0, Q, beta, gamma);
    const auto r = solve(to_spec(bc, 30.0), SolveOptions{.method = Method::regular_precession});
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_NEAR(r->J_nd(), beta * beta * gamma * gamma, 1e-9);
    EXPECT_LT(r->bc_residual(), 1e-9);
    // |ε| is constant = |βγ| (5.19).
    for (double t : {0.0, 7.0, 19.0, 30.0}) {
      EXPECT_NEAR(r->at(t).eps.norm() * 900.0, std::abs(beta * gamma), 1e-9);
    }
    // auto picks the exact case.
    const auto a = solve(to_spec(bc, 30.0));
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->method(), Method::regular_precession);
  }
}

TEST(RegularPrecession, NotApplicableToThePaperCase) {
  const auto r = solve(to_spec(test::paper_case(), 1.0), SolveOptions{.method = Method::regular_precession});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::not_applicable);
}

// --- Profile: scaling, signs, compact form, verification -------------------------------------------------------

TEST(Profile, PhysicalUnitsScaleWithT) {
  const auto bc = eigenaxis_case(test::paper_q0(), Vec3::UnitZ(), 1.0, 0.2, -0.1);
  const auto r1 = solve(to_spec(bc, 1.0), SolveOptions{.method = Method::eigenaxis});
  const auto r60 = solve(to_spec(bc, 60.0), SolveOptions{.method = Method::eigenaxis});
  ASSERT_TRUE(r1.ok() && r60.ok());
  EXPECT_NEAR(r1->J_nd(), r60->J_nd(), 1e-12);
  EXPECT_NEAR(r60->J() * std::pow(60.0, 3), r1->J(), 1e-12);
  EXPECT_NEAR(r60->at(30.0).w.norm() * 60.0, r1->at(0.5).w.norm(), 1e-12);
  EXPECT_NEAR(r60->at(30.0).eps.norm() * 3600.0, r1->at(0.5).eps.norm(), 1e-12);
  EXPECT_NEAR(r60->peak_eps_rad_s2() * 3600.0, r1->peak_eps_rad_s2(), 1e-12);
}

TEST(Profile, NegatedQuaternionsChangeNothing) {
  const auto bc = eigenaxis_case(test::paper_q0(), Vec3{0.2, 0.9, -0.1}.normalized(), 2.7, 0.4, 0.3);
  auto neg = bc;
  neg.q0.coeffs() *= -1.0;
  auto negT = bc;
  negT.qT.coeffs() *= -1.0;
  const auto r = solve(to_spec(bc, 5.0));
  const auto rn = solve(to_spec(neg, 5.0));
  const auto rt = solve(to_spec(negT, 5.0));
  ASSERT_TRUE(r.ok() && rn.ok() && rt.ok());
  EXPECT_NEAR(r->J(), rn->J(), 1e-12);
  EXPECT_NEAR(r->J(), rt->J(), 1e-12);
}

TEST(Profile, CompactParametersRebuildTheSameLaw) {
  const auto bc = regular_precession_case(test::paper_q0(), Quat{0.3, 0.2, 0.9, 0.1}.normalized(), 1.0, 2.0);
  const auto r = solve(to_spec(bc, 60.0));
  ASSERT_TRUE(r.ok());
  const LawParameters p = r->parameters();
  EXPECT_EQ(p.count, 14u);
  const auto back = Profile::from_parameters(r->method(), r->T_s(), p);
  ASSERT_TRUE(back.ok());
  for (double t : {0.0, 12.5, 60.0}) {
    EXPECT_LT(attitude_residual(back->at(t).q, r->at(t).q), 1e-15);
    EXPECT_LT((back->at(t).w - r->at(t).w).norm(), 1e-15);
  }
  LawParameters bad = p;
  bad.values[3] = std::nan("");
  EXPECT_EQ(Profile::from_parameters(r->method(), 60.0, bad).error().code(), ErrorCode::non_finite);
  bad = p;
  bad.count = 5;
  EXPECT_EQ(Profile::from_parameters(r->method(), 60.0, bad).error().code(), ErrorCode::bad_request);
}

TEST(Verification, DetectsAWrongLaw) {
  // A law that meets ω at both ends but ends at the wrong attitude must fail the independent check.
  const auto bc = eigenaxis_case(test::paper_q0(), Vec3::UnitX(), 1.0, 0.1, 0.1);
  auto law = solve_eigenaxis(bc);
  ASSERT_TRUE(law.ok());
  ConicalLaw wrong = law.value();
  wrong.c = conical_coefficients(0.0, 0.0, 0.0, 0.0, 1.0 + 1e-6, 0.1, 0.1);
  const BoundaryCheck good = check_boundary(Profile(Method::eigenaxis, 1.0, law.value()), bc);
  const BoundaryCheck bad = check_boundary(Profile(Method::eigenaxis, 1.0, wrong), bc);
  EXPECT_LT(good.max(), 1e-10);   // the RK4 check itself: ~1e-12 here
  EXPECT_GT(bad.attitude, 4e-7);  // sin(1e-6/2)
}

// The check's own integration error, on the solver's answers: against RK4 on 2,000 steps per radian of the same
// scale, the check's attitude residual must agree to 1e-10, ten times below the 1e-9 tolerance. The set (seed 13,
// the bench's distribution, methods in turn) holds the answer whose check erred by 9.5e-10 when the step count
// followed the peak rate alone (slow rate, large acceleration: verify.cpp).
TEST(Verification, OwnErrorIsTenTimesBelowTheTolerance) {
  using Q4 = std::array<double, 4>;
  const auto fine_end = [](const Profile& p, const Quat& q0) {
    const double scale = std::max({1.0, p.peak_w_rad_s() * p.T_s(), std::sqrt(p.peak_eps_rad_s2()) * p.T_s()});
    const int n = static_cast<int>(std::ceil(2000.0 * scale));
    const double h = 1.0 / n;
    const auto f = [](const Q4& q, const Vec3& w) {  // ½ q ∘ (0, w)
      return Q4{0.5 * (-q[1] * w.x() - q[2] * w.y() - q[3] * w.z()), 0.5 * (q[0] * w.x() + q[2] * w.z() - q[3] * w.y()),
                0.5 * (q[0] * w.y() + q[3] * w.x() - q[1] * w.z()), 0.5 * (q[0] * w.z() + q[1] * w.y() - q[2] * w.x())};
    };
    const auto plus = [](const Q4& q, const Q4& k, double s) {
      return Q4{q[0] + s * k[0], q[1] + s * k[1], q[2] + s * k[2], q[3] + s * k[3]};
    };
    Q4 q{q0.w(), q0.x(), q0.y(), q0.z()};
    for (int i = 0; i < n; ++i) {
      const double t = i * h;
      const Vec3 w1 = p.at_nd(t).w, wm = p.at_nd(t + 0.5 * h).w, w2 = p.at_nd(t + h).w;
      const Q4 k1 = f(q, w1), k2 = f(plus(q, k1, 0.5 * h), wm), k3 = f(plus(q, k2, 0.5 * h), wm),
               k4 = f(plus(q, k3, h), w2);
      for (std::size_t j = 0; j < 4; ++j) q[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    }
    return Quat{q[0], q[1], q[2], q[3]}.normalized();
  };
  std::mt19937_64 rng(13);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto quat = [&] { return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized(); };
  const auto rate = [&]() -> Vec3 { return Vec3{n(rng), n(rng), n(rng)}.normalized() * (1.5 * u(rng)); };
  double worst = 0.0;
  int checked = 0;
  for (int c = 0; c < 1000; ++c) {
    ManeuverSpec spec;
    spec.q0 = quat();
    spec.qT = quat();
    spec.w0_rad_s = rate() / 60.0;
    spec.wT_rad_s = rate() / 60.0;
    spec.T_s = 60.0;
    if (c % 2 == 1 || c < 800) continue;  // quasi_optimal answers; the last 200 cases hold the one cited above
    SolveOptions options;
    options.method = Method::quasi_optimal;
    const auto r = solve(spec, options);
    if (!r.ok()) continue;
    ++checked;
    const BoundaryConditions bc{spec.q0, spec.w0_rad_s * spec.T_s, spec.qT, spec.wT_rad_s * spec.T_s};
    const double fine = attitude_residual(fine_end(r.value(), spec.q0), spec.qT);
    worst = std::max(worst, std::abs(check_boundary(r.value(), bc).attitude - fine));
  }
  EXPECT_GT(checked, 60);
  EXPECT_LT(worst, 1e-10) << "over " << checked << " answers";
}

TEST(Verification, AnUnverifiedProfileIsNeverReturned) {
  // With a tolerance below what any integration can reach, solve() must answer verification_failed, not ok.
  const auto bc = eigenaxis_case(test::paper_q0(), Vec3::UnitX(), 1.0, 0.1, 0.1);
  SolveOptions o{.method = Method::eigenaxis};
  o.verify_tolerance = 1e-30;
  const auto r = solve(to_spec(bc, 1.0), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::verification_failed);
  EXPECT_FALSE(is_rejection(r.error().code()));
}

TEST(Verification, RandomPrecessionsVerifyAndConserveUnitNorm) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 50; ++i) {
    const auto bc = regular_precession_case(random_unit(rng), random_unit(rng), u(rng), u(rng));
    const auto r = solve(to_spec(bc, 100.0), SolveOptions{.method = Method::regular_precession});
    ASSERT_TRUE(r.ok()) << i << ": " << r.error().message();
    for (int k = 0; k <= 8; ++k) EXPECT_NEAR(r->at(12.5 * k).q.norm(), 1.0, 1e-13);
  }
}

}  // namespace
}  // namespace poinsot::solver
