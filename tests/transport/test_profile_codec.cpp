// ReferenceProfile <-> solver::Profile. Expected values: the solver's own evaluation of the same law (a decoded
// profile must evaluate bit-for-bit like the original; the samples must be the original's states).
#include <gtest/gtest.h>

#include <cmath>

#include "poinsot/solver/quaternion.hpp"
#include "poinsot/transport/profile_codec.hpp"

namespace pt = poinsot::transport;
namespace ps = poinsot::solver;

namespace {

ps::Profile conical_profile() {
  ps::ConicalLaw law;
  law.q0 = ps::Quat(0.9, 0.1, -0.3, 0.2).normalized();
  law.alpha1 = 0.3;
  law.alpha2 = -0.7;
  law.c = {0.5, -1.25, 0.75, 2.0, -0.5, 0.0, 0.125, 1.5};
  ps::Profile p(ps::Method::quasi_optimal, 20.0, law);
  p.set_bc_residual(3e-13);
  return p;
}

void expect_same_state(const ps::KinematicState& a, const ps::KinematicState& b) {
  EXPECT_EQ(ps::to_wxyz(a.q), ps::to_wxyz(b.q));
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.eps, b.eps);
}

}  // namespace

TEST(ProfileCodec, RoundTripEvaluatesIdentically) {
  const ps::Profile original = conical_profile();
  auto msg = pt::make_reference_profile(original, "sc-1", "req-7", 1.0e9, 0.0);
  ASSERT_TRUE(msg.ok()) << msg.error().message();
  EXPECT_EQ(msg->method, "quasi_optimal");
  EXPECT_EQ(msg->law_kind, pt::kLawConical);
  EXPECT_EQ(msg->law_parameter_count, 14);
  EXPECT_TRUE(msg->samples.empty());
  EXPECT_EQ(msg->J_rad2_s3, original.J());
  EXPECT_EQ(msg->bc_residual, 3e-13);
  auto back = pt::to_solver_profile(*msg);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->method(), ps::Method::quasi_optimal);
  EXPECT_EQ(back->T_s(), 20.0);
  EXPECT_EQ(back->bc_residual(), 3e-13);
  for (double t : {0.0, 0.1, 5.0, 13.3, 20.0}) expect_same_state(back->at(t), original.at(t));
}

TEST(ProfileCodec, SamplesAreTheLawsStatesAndIncludeTheEnd) {
  const ps::Profile original = conical_profile();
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
