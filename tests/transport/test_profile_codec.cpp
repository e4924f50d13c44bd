// ReferenceProfile <-> solver::Profile. Expected values: the solver's own evaluation of the same law (a decoded
// profile must evaluate bit-for-bit like the original; the samples must be the original's states).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <utility>
#include <variant>

#include "poinsot/solver/quaternion.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/profile_codec.hpp"

namespace pt = poinsot::transport;
namespace ps = poinsot::solver;

namespace {

// A quasi-optimal profile of a 20 s manoeuvre with non-zero boundary rates, as the planner publishes it.
ps::ManeuverSpec spec() {
  ps::ManeuverSpec s;
  s.q0 = ps::Quat(0.9, 0.1, -0.3, 0.2).normalized();
  s.w0_rad_s = {0.01, -0.02, 0.005};
  s.qT = ps::Quat(0.2, 0.7, 0.1, -0.4).normalized();
  s.wT_rad_s = {-0.01, 0.0, 0.015};
  s.T_s = 20.0;
  return s;
}

ps::VerifiedProfile conical_profile() {
  ps::SolveOptions o;
  o.method = ps::Method::quasi_optimal;
  return ps::solve(spec(), o).value();
}

void expect_same_state(const ps::KinematicState& a, const ps::KinematicState& b) {
  EXPECT_EQ(ps::to_wxyz(a.q), ps::to_wxyz(b.q));
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.eps, b.eps);
}

}  // namespace

TEST(ProfileCodec, RoundTripEvaluatesIdentically) {
  const ps::VerifiedProfile original = conical_profile();
  auto msg = pt::make_reference_profile(original, "sc-1", "req-7", 1.0e9, 0.0);
  ASSERT_TRUE(msg.ok()) << msg.error().message();
  EXPECT_EQ(msg->method, "quasi_optimal");
  EXPECT_EQ(msg->law_kind, pt::kLawConical);
  EXPECT_EQ(msg->law_parameter_count, 14);
  EXPECT_TRUE(msg->samples.empty());
  EXPECT_EQ(msg->J_rad2_s3, original.J());
  EXPECT_EQ(msg->bc_residual, original.bc_residual());
  EXPECT_LE(original.bc_residual(), 1e-9);
  auto back = pt::to_solver_profile(*msg);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->method(), ps::Method::quasi_optimal);
  EXPECT_EQ(back->T_s(), 20.0);
  for (double t : {0.0, 0.1, 5.0, 13.3, 20.0}) expect_same_state(back->at(t), original.at(t));
  // The decoded law is a plain Profile: verified again against the request's boundary conditions, it gives the
  // publisher's residual, since it is the same law.
  const auto verified = ps::verify(back.value(), ps::to_dimensionless(spec()), 1e-9);
  ASSERT_TRUE(verified.ok()) << verified.error().message();
  EXPECT_EQ(verified->bc_residual(), original.bc_residual());
}

TEST(ProfileCodec, ADecodedProfileIsUnverifiedUntilCheckedAgainstItsRequest) {
  static_assert(std::is_same_v<decltype(pt::to_solver_profile(std::declval<const pt::ReferenceProfile&>())),
                               ps::Result<ps::Profile>>);
  static_assert(!std::is_constructible_v<ps::VerifiedProfile, const ps::Profile&>);
  auto msg = pt::make_reference_profile(conical_profile(), "sc-1", "req-7", 0.0).value();
  msg.bc_residual = 0.0;  // what the sender claims does not make it verified
  auto back = pt::to_solver_profile(msg);
  ASSERT_TRUE(back.ok());
  ps::ManeuverSpec other = spec();
  other.qT = ps::Quat(1.0, 0.0, 0.0, 0.0);  // a request the law does not answer
  const auto verified = ps::verify(back.value(), ps::to_dimensionless(other), 1e-9);
  ASSERT_FALSE(verified.ok());
  EXPECT_EQ(verified.error().code(), ps::ErrorCode::verification_failed);
}

TEST(ProfileCodec, SamplesAreTheLawsStatesAndIncludeTheEnd) {
  const ps::VerifiedProfile original = conical_profile();
  auto msg = pt::make_reference_profile(original, "sc-1", "req-7", 0.0, 3.0);  // 0, 3, ..., 18, then 20
  ASSERT_TRUE(msg.ok());
  ASSERT_EQ(msg->samples.size(), 8U);
  EXPECT_EQ(msg->samples.back().t_s, 20.0);
  for (const auto& s : msg->samples) {
    const ps::KinematicState x = original.at(s.t_s);
    EXPECT_EQ(s.q, ps::to_wxyz(x.q));
    EXPECT_EQ(s.w_rad_s[2], x.w.z());
    EXPECT_EQ(s.eps_rad_s2[0], x.eps.x());
  }
  auto exact = pt::make_reference_profile(original, "sc-1", "req-7", 0.0, 0.5);  // 20 / 0.5: T on the grid
  ASSERT_TRUE(exact.ok());
  EXPECT_EQ(exact->samples.size(), 41U);
}

TEST(ProfileCodec, TooManySamplesIsAnErrorNotATruncation) {
  auto msg = pt::make_reference_profile(conical_profile(), "sc-1", "req-7", 0.0, 0.01);  // 2,001 samples
  ASSERT_FALSE(msg.ok());
  EXPECT_EQ(msg.error().code(), pt::ErrorCode::bound_exceeded);
  EXPECT_EQ(pt::make_reference_profile(conical_profile(), "s", "r", 0.0, -1.0).error().code(),
            pt::ErrorCode::invalid_argument);
}

TEST(ProfileCodec, BadMessagesAreCodedSolverErrors) {
  auto msg = pt::make_reference_profile(conical_profile(), "sc-1", "req-7", 0.0).value();
  auto bad = msg;
  bad.method = "warp_drive";
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::unknown_method);
  bad = msg;
  bad.law_parameter_count = 13;  // a conical law has 14
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_request);
  bad = msg;
  bad.law_kind = 9;
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_request);
  bad = msg;
  bad.T_s = -1.0;
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_duration);
}

// ---- Vehicle, limits and optimal_torque's law (issue 11) ------------------------------------------------------------

namespace {

// Rest to rest, 60° about a non-principal axis in 40 s, for a vehicle with products of inertia: optimal_torque's
// law is a genuine dynamic extremal (not the plane rotation), and its inertia has all six entries.
ps::ManeuverSpec vehicle_spec() {
  ps::ManeuverSpec s;
  s.q0 = ps::Quat(1, 0, 0, 0);
  const ps::Vec3 axis = ps::Vec3(1, 2, 3).normalized();
  const double phi = M_PI / 3;
  s.qT = ps::Quat(std::cos(phi / 2), std::sin(phi / 2) * axis.x(), std::sin(phi / 2) * axis.y(),
                  std::sin(phi / 2) * axis.z());
  s.T_s = 40.0;
  ps::Mat3 I;
  I << 120, -4, 2.5, -4, 210, -7, 2.5, -7, 290;
  s.vehicle = ps::Vehicle{I};
  return s;
}

}  // namespace

TEST(ProfileCodec, TorqueLawTravelsWholeAsThirteenNumbersAndTheInertia) {
  const ps::ManeuverSpec spec = vehicle_spec();
  const auto solved = ps::solve(spec, ps::SolveOptions{.method = ps::Method::optimal_torque});
  ASSERT_TRUE(solved.ok()) << solved.error().message();
  ASSERT_TRUE(std::holds_alternative<ps::TorqueLaw>(solved->law()));
  const auto msg = pt::make_reference_profile(solved.value(), "sc-1", "torque", 100.0, 0.0,
                                              pt::PlanContext{spec.vehicle, {}, false, ps::LimitKind::none});
  ASSERT_TRUE(msg.ok()) << msg.error().message();
  EXPECT_EQ(msg->law_kind, pt::kLawTorque);
  EXPECT_EQ(msg->law_parameter_count, 13);
  EXPECT_EQ(msg->inertia_kg_m2, (pt::Matrix3{120, -4, 2.5, -4, 210, -7, 2.5, -7, 290}));
  // The torque fields are the solver's own summary of the profile.
  const ps::TorqueSummary t = ps::torque_summary(solved.value(), *spec.vehicle);
  EXPECT_EQ(msg->J_torque_N2m2s, t.J_torque);
  EXPECT_EQ(msg->peak_torque_Nm, (pt::Vector3{t.peak_axis_Nm.x(), t.peak_axis_Nm.y(), t.peak_axis_Nm.z()}));
  EXPECT_EQ(msg->peak_torque_norm_Nm, t.peak_norm_Nm);
  EXPECT_GT(msg->J_torque_N2m2s, 0.0);

  auto back = pt::to_solver_profile(*msg);
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_TRUE(std::holds_alternative<ps::TorqueLaw>(back->law()));
  const auto& a = std::get<ps::TorqueLaw>(solved->law());
  const auto& b = std::get<ps::TorqueLaw>(back->law());
  // The dimensionless inertia is rebuilt bit for bit (I / (trace / 3), as the solver made it), and so is J.
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.scale_kg_m2, b.scale_kg_m2);
  EXPECT_NEAR(b.J, a.J, 1e-15 * a.J);
  for (double tt : {0.0, 3.3, 20.0, 31.7, 40.0}) {
    const ps::KinematicState x = solved->at(tt), y = back->at(tt);
    EXPECT_LT(ps::attitude_error_angle_rad(x.q, y.q), 1e-15) << tt;
    EXPECT_LT((x.w - y.w).norm(), 1e-17) << tt;
    EXPECT_LT((x.eps - y.eps).norm(), 1e-18) << tt;
  }
  // The torque the decoded law implies is the same feedforward torque.
  const ps::TorqueSummary t2 = ps::torque_summary(back.value(), *spec.vehicle);
  EXPECT_NEAR(t2.J_torque, t.J_torque, 1e-12 * t.J_torque);
}

TEST(ProfileCodec, TorqueLawWithoutItsInertiaIsAnErrorNotAGuess) {
  const ps::ManeuverSpec spec = vehicle_spec();
  const auto solved = ps::solve(spec, ps::SolveOptions{.method = ps::Method::optimal_torque});
  ASSERT_TRUE(solved.ok());
  // Without the request's vehicle the law's own inertia is carried (equal to rounding).
  auto msg = pt::make_reference_profile(solved.value(), "sc-1", "torque", 0.0).value();
  EXPECT_EQ(msg.law_kind, pt::kLawTorque);
  EXPECT_NEAR(msg.inertia_kg_m2[1], -4.0, 1e-12);
  ASSERT_TRUE(pt::to_solver_profile(msg).ok());
  auto bad = msg;
  bad.inertia_kg_m2 = {};
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_request);
  bad = msg;
  bad.law_parameter_count = 16;
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_request);
  bad = msg;
  bad.inertia_kg_m2[0] = -1.0;  // not positive definite
  EXPECT_EQ(pt::to_solver_profile(bad).error().code(), ps::ErrorCode::bad_inertia);
}

TEST(ProfileCodec, NoVehicleLeavesTheNewFieldsZero) {
  const auto msg = pt::make_reference_profile(conical_profile(), "sc-1", "req-7", 0.0).value();
  EXPECT_EQ(msg.inertia_kg_m2, pt::Matrix3{});
  EXPECT_EQ(msg.J_torque_N2m2s, 0.0);
  EXPECT_EQ(msg.peak_torque_Nm, pt::Vector3{});
  EXPECT_FALSE(msg.min_T);
  EXPECT_TRUE(msg.binding_limit.empty());
  EXPECT_FALSE(pt::vehicle_from(msg.inertia_kg_m2).has_value());
}

TEST(ProfileCodec, RequestFieldsBecomeTheSolversSpec) {
  pt::ManeuverRequest r;
  r.T_s = 30.0;
  ps::ManeuverSpec s = pt::spec_of(r);  // all new fields zero: as before
  EXPECT_FALSE(s.vehicle.has_value());
  EXPECT_FALSE(s.actuator_limits.any());
  EXPECT_EQ(s.T_s, 30.0);
  r.inertia_kg_m2 = {10, 1, 0, 1, 20, 0, 0, 0, 30};
  r.limit_torque_Nm = {0.1, 0.0, 0.3};
  r.limit_rate_rad_s = 0.05;
  r.min_T = true;
  s = pt::spec_of(r);
  ASSERT_TRUE(s.vehicle.has_value());
  EXPECT_EQ(s.vehicle->inertia_kg_m2(0, 1), 1.0);
  EXPECT_EQ(s.vehicle->inertia_kg_m2(2, 2), 30.0);
  EXPECT_EQ(s.actuator_limits.torque_Nm, ps::Vec3(0.1, 0.0, 0.3));
  EXPECT_EQ(s.actuator_limits.rate_rad_s, 0.05);
  EXPECT_EQ(s.T_s, 3600.0);  // min T: T_max, 0 = the default
  r.T_max_s = 500.0;
  EXPECT_EQ(pt::T_max_of(r), 500.0);
  EXPECT_EQ(pt::to_matrix3(s.vehicle->inertia_kg_m2), r.inertia_kg_m2);
}

TEST(ProfileCodec, LimitsAndMinimumTTravelInTheProfile) {
  const ps::ActuatorLimits limits{ps::Vec3(0.5, 0.6, 0.7), 0.02, 0.001};
  const auto msg = pt::make_reference_profile(conical_profile(), "sc-1", "req-7", 0.0, 0.0,
                                              pt::PlanContext{std::nullopt, limits, true, ps::LimitKind::torque_z});
  ASSERT_TRUE(msg.ok());
  EXPECT_EQ(msg->limit_torque_Nm, (pt::Vector3{0.5, 0.6, 0.7}));
  EXPECT_EQ(msg->limit_rate_rad_s, 0.02);
  EXPECT_EQ(msg->limit_accel_rad_s2, 0.001);
  EXPECT_TRUE(msg->min_T);
  EXPECT_EQ(msg->binding_limit, "torque_Nm[2]");
  EXPECT_EQ(pt::limits_of(*msg).torque_Nm, limits.torque_Nm);
}
