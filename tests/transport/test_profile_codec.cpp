// ReferenceProfile <-> solver::Profile. Expected values: the solver's own evaluation of the same law (a decoded
// profile must evaluate bit-for-bit like the original; the samples must be the original's states).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <utility>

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
