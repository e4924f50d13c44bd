// planner::Core under the Tester harness: requests in; the statuses, profiles and heartbeat counters it produces,
// recorded in the order the component's ports would publish them (profile before status). No participant.
// Expected numbers: the paper's case (6.6)-(6.7) in physical units (T = 60 s), J·T³ = 0.47813, the true optimum
// (NOTES.md §2) that auto returns over the closed form's 0.47967 (paper §9 prints 0.4797; NOTES.md §4); error codes
// from docs/planner.md.
#include <cmath>
#include <limits>
#include <string>

#include "core.hpp"
#include "poinsot/transport/messages.hpp"
#include "tester.hpp"

namespace tp = poinsot::transport;
using poinsot::planner::Core;
using poinsot::planner::Outcome;
using poinsot::planner::PlannerConfig;
using poinsot::tester::History;
using poinsot::tester::paper_request;

namespace {

// One output port per topic the planner writes, plus the heartbeat counters after each input.
struct PlannerTester {
  explicit PlannerTester(PlannerConfig config = {}) : core(std::move(config)) {}

  void send(const tp::ManeuverRequest& r) {
    Outcome out = core.handle(r);
    if (out.kind == Outcome::Kind::answered) {
      if (out.profile) {
        profiles.push(*out.profile);
        order.push("profile:" + out.profile->request_id);
      }
      statuses.push(out.status);
      order.push("status:" + out.status.request_id);
    }
    tp::Heartbeat hb;
    hb.solves = core.solves();
    hb.solve_time_mean_us = core.solve_time_mean_us();
    hb.solve_time_max_us = core.solve_time_max_us();
    heartbeats.push(hb);
  }

  Core core;
  History<tp::ManeuverStatus> statuses;
  History<tp::ReferenceProfile> profiles;
  History<tp::Heartbeat> heartbeats;
  History<std::string> order;
};

}  // namespace

TEST(PlannerTester, PapersCaseGivesProfileThenOneOkStatus) {
  PlannerTester t;
  t.send(paper_request("r1"));
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 1);
  POINSOT_ASSERT_HISTORY_SIZE(t.profiles, 1);
  EXPECT_EQ(t.order.at(0), "profile:r1");
  EXPECT_EQ(t.order.at(1), "status:r1");
  const tp::ManeuverStatus& s = t.statuses.at(0);
  EXPECT_EQ(s.code, tp::StatusCode::ok);
  EXPECT_EQ(s.spacecraft_id, "sc-1");
  EXPECT_TRUE(s.error_code.empty());
  EXPECT_GT(s.solve_time_us, 0.0);
  const tp::ReferenceProfile& p = t.profiles.at(0);
  EXPECT_EQ(p.request_id, "r1");
  EXPECT_EQ(p.method, "optimal");      // auto: cheaper than the closed form on this case (docs/planner.md)
  EXPECT_NEAR(p.J_nd, 0.47813, 5e-6);  // NOTES.md §2
  EXPECT_NEAR(p.J_rad2_s3 * 60.0 * 60.0 * 60.0, p.J_nd, 1e-9 * p.J_nd);  // J_nd = J·T³
  EXPECT_DOUBLE_EQ(p.T_s, 60.0);
  EXPECT_LT(p.bc_residual, 1e-9);  // verified by independent integration before leaving the solver
  EXPECT_EQ(t.heartbeats.last().solves, 1U);
}

TEST(PlannerTester, TypedQuaternionIsNormalisedAndSaidInTheOkStatus) {
  PlannerTester t;
  tp::ManeuverRequest r = paper_request("typed");
  r.q0 = {0.7071, 0.7071, 0.0, 0.0};  // norm 0.99999041: within 1e-3 of 1
  t.send(r);
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 1);
  EXPECT_EQ(t.statuses.at(0).code, tp::StatusCode::ok);
  EXPECT_EQ(t.statuses.at(0).error_message, "q0 normalised from norm 0.99999041");
  POINSOT_ASSERT_HISTORY_SIZE(t.profiles, 1);
}

TEST(PlannerTester, DuplicateIdsAreAnsweredOnceAndNotSolvedAgain) {
  PlannerTester t;
  for (int i = 0; i < 3; ++i) t.send(paper_request("same"));
  t.send(paper_request("same", "sc-2"));  // another spacecraft: another request
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 2);
  POINSOT_ASSERT_HISTORY_SIZE(t.profiles, 2);
  EXPECT_EQ(t.statuses.at(1).spacecraft_id, "sc-2");
  EXPECT_EQ(t.core.duplicates(), 2U);
  // The solver ran twice, not four times: the heartbeat history shows solves 1, 1, 1, 2.
  EXPECT_EQ(t.heartbeats.at(0).solves, 1U);
  EXPECT_EQ(t.heartbeats.at(2).solves, 1U);
  EXPECT_EQ(t.heartbeats.at(3).solves, 2U);
}

TEST(PlannerTester, UnservedSpacecraftGetsNoAnswerAtAll) {
  PlannerConfig c;
  c.spacecraft = {"sc-1"};
  PlannerTester t(c);
  t.send(paper_request("a", "sc-9"));
  t.send(paper_request("b", "sc-1"));
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 1);
  EXPECT_EQ(t.statuses.at(0).request_id, "b");
  EXPECT_EQ(t.core.not_served(), 1U);
}

TEST(PlannerTester, BadInputIsRejectedWithItsCodeAndNoProfile) {
  PlannerTester t;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tp::ManeuverRequest r = paper_request("nan-q0");
  r.q0[1] = nan;
  t.send(r);
  r = paper_request("T-zero");
  r.T_s = 0.0;
  t.send(r);
  r = paper_request("unknown-method");
  r.method = "bang_bang";
  t.send(r);
  r = paper_request("");
  t.send(r);
  r = paper_request("period-negative");
  r.sample_period_s = -0.1;
  t.send(r);
  r = paper_request("period-too-fine");
  r.sample_period_s = 1e-3;  // 60,001 samples > the IDL's 1,024
  t.send(r);
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 6);
  EXPECT_TRUE(t.profiles.empty());
  const char* expected[] = {"non_finite",  "bad_duration", "unknown_method",
                            "bad_request", "bad_request",  "bad_sample_time"};
  for (std::size_t i = 0; i < 6; ++i) {
    SCOPED_TRACE(t.statuses.at(i).request_id);
    EXPECT_EQ(t.statuses.at(i).code, tp::StatusCode::rejected);
    EXPECT_EQ(t.statuses.at(i).error_code, expected[i]);
    EXPECT_FALSE(t.statuses.at(i).error_message.empty());
  }
  EXPECT_EQ(t.statuses.count([](const tp::ManeuverStatus& s) { return s.code == tp::StatusCode::ok; }), 0U);
}

TEST(PlannerTester, MessagesAreCutToTheIdlBounds) {
  tp::ManeuverRequest r = paper_request("x");
  const tp::ManeuverStatus s =
      Core::status_of(r, poinsot::planner::PlannerError::publish_failed, std::string(1000, 'm'), 0.0);
  EXPECT_EQ(s.code, tp::StatusCode::failed);
  EXPECT_EQ(s.error_code, "publish_failed");
  EXPECT_EQ(s.error_message.size(), tp::kMaxErrorMessageLength);
  EXPECT_TRUE(tp::validate(s).ok());
  // Every code either enum can put on the wire fits the IDL's bound.
  for (int c = 0; c <= static_cast<int>(poinsot::solver::ErrorCode::unsupported); ++c) {
    EXPECT_LE(poinsot::solver::to_string(static_cast<poinsot::solver::ErrorCode>(c)).size(), tp::kMaxErrorCodeLength);
  }
  EXPECT_EQ(Core::status_of(r, poinsot::solver::ErrorCode::no_root, "m", 1.0).code, tp::StatusCode::failed);
  EXPECT_EQ(Core::status_of(r, poinsot::solver::ErrorCode::non_finite, "m", 1.0).code, tp::StatusCode::rejected);
}

TEST(PlannerTester, SampledCopyFollowsTheRequestedPeriod) {
  PlannerTester t;
  tp::ManeuverRequest r = paper_request("sampled");
  r.sample_period_s = 1.0;
  r.epoch_s = 100.0;
  t.send(r);
  POINSOT_ASSERT_HISTORY_SIZE(t.profiles, 1);
  const tp::ReferenceProfile& p = t.profiles.at(0);
  EXPECT_DOUBLE_EQ(p.epoch_s, 100.0);
  ASSERT_EQ(p.samples.size(), 61U);  // t = 0, 1, ..., 60 s
  EXPECT_DOUBLE_EQ(p.samples.back().t_s, 60.0);
  // The law meets the request's end state (verified profile): the last sample's attitude is qT.
  double dot = 0.0;
  for (int k = 0; k < 4; ++k) {
    dot += p.samples.back().q[static_cast<std::size_t>(k)] * r.qT[static_cast<std::size_t>(k)];
  }
  EXPECT_NEAR(std::abs(dot), 1.0, 1e-9);
}

// ---- Vehicle, limits and minimum T over the bus (issue 11) ---------------------------------------------------------
// Expected numbers: rest to rest by 90° about z for I3 = 300 kg·m² is the plane rotation, peak torque I3·6Φ/T² at the
// ends: 0.785 N·m at T = 60 s, and the shortest T for 0.5 N·m is sqrt(I3·6Φ/0.5) = 75.20 s (closed form; the search
// returns it to 0.1%, never below).

namespace {

tp::ManeuverRequest plane_request(const std::string& id) {
  tp::ManeuverRequest r;
  r.spacecraft_id = "sc-1";
  r.request_id = id;
  r.qT = {std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4)};
  r.T_s = 60.0;
  r.inertia_kg_m2 = {100, 0, 0, 0, 200, 0, 0, 0, 300};
  return r;
}

}  // namespace

TEST(PlannerTester, VehicleLimitsAndMinimumTArePlannedAsPoinsotSolveDoes) {
  PlannerTester t;
  t.send(plane_request("vehicle"));  // no limits: torque fields only
  tp::ManeuverRequest violated = plane_request("violated");
  violated.limit_torque_Nm = {0.5, 0.5, 0.5};
  t.send(violated);
  tp::ManeuverRequest min = violated;
  min.request_id = "min";
  min.min_T = true;
  min.T_s = 0.0;  // ignored
  t.send(min);
  tp::ManeuverRequest negative = plane_request("negative");
  negative.limit_rate_rad_s = -1.0;
  t.send(negative);
  tp::ManeuverRequest torque_law = min;
  torque_law.request_id = "torque-law";
  torque_law.method = "optimal_torque";
  t.send(torque_law);

  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 5);
  POINSOT_ASSERT_HISTORY_SIZE(t.profiles, 3);
  EXPECT_EQ(t.statuses.at(0).code, tp::StatusCode::ok);
  const tp::ReferenceProfile& p = t.profiles.at(0);
  EXPECT_EQ(p.inertia_kg_m2, plane_request("").inertia_kg_m2);
  EXPECT_NEAR(p.peak_torque_Nm[2], 300.0 * 6 * (M_PI / 2) / 3600, 1e-9);
  EXPECT_NEAR(p.J_torque_N2m2s, 300.0 * 300.0 * 12 * (M_PI / 2) * (M_PI / 2) / (60.0 * 60.0 * 60.0), 1e-9);
  EXPECT_FALSE(p.min_T);

  EXPECT_EQ(t.statuses.at(1).code, tp::StatusCode::failed);  // a limit exceeded is a failure, never a silent ok
  EXPECT_EQ(t.statuses.at(1).error_code, "limit_exceeded");
  EXPECT_NE(t.statuses.at(1).error_message.find("torque_Nm[2]"), std::string::npos) << t.statuses.at(1).error_message;

  EXPECT_EQ(t.statuses.at(2).code, tp::StatusCode::ok) << t.statuses.at(2).error_message;
  const tp::ReferenceProfile& m = t.profiles.at(1);
  const double T_min = std::sqrt(300.0 * 6 * (M_PI / 2) / 0.5);
  EXPECT_GE(m.T_s, T_min * (1 - 1e-9));
  EXPECT_LE(m.T_s, T_min * 1.001);
  EXPECT_TRUE(m.min_T);
  EXPECT_EQ(m.binding_limit, "torque_Nm[2]");
  EXPECT_LE(m.peak_torque_Nm[2], 0.5);
  EXPECT_GT(m.peak_torque_Nm[2], 0.5 * 0.997);  // T within 0.1% of T_min: the peak within 0.2% of the limit
  EXPECT_EQ(m.limit_torque_Nm, (tp::Vector3{0.5, 0.5, 0.5}));

  EXPECT_EQ(t.statuses.at(3).code, tp::StatusCode::rejected);
  EXPECT_EQ(t.statuses.at(3).error_code, "bad_request");

  // optimal_torque's law travels whole (13 numbers + the inertia) and rebuilds to the same T and torque.
  EXPECT_EQ(t.statuses.at(4).code, tp::StatusCode::ok) << t.statuses.at(4).error_message;
  const tp::ReferenceProfile& q = t.profiles.at(2);
  EXPECT_EQ(q.method, "optimal_torque");
  EXPECT_EQ(q.law_kind, tp::kLawTorque);
  EXPECT_EQ(q.law_parameter_count, 13);
  EXPECT_LE(q.T_s, T_min * 1.001);  // about a principal axis the dynamic optimum is the plane rotation
  EXPECT_GE(q.T_s, T_min * (1 - 1e-6));
}
