// monitor::judge under the Tester harness: manoeuvres followed as the monitor's callbacks would record them (request,
// status, profile, telemetry rows) go in; the verdict history comes out. No participant, no files.
// Expected numbers: a flight that is the law itself has zero error (to the verification's 1e-9); an attitude
// rotated by a known angle about a body axis has exactly that error (closed form: the angle of exp{e·a/2} is a).
#include <cmath>
#include <string>

#include "judge.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/profile_codec.hpp"
#include "tester.hpp"

namespace tp = poinsot::transport;
namespace solver = poinsot::solver;
using poinsot::monitor::JudgeLimits;
using poinsot::monitor::Manoeuvre;
using poinsot::monitor::Row;
using poinsot::monitor::Verdict;
using poinsot::tester::History;

static poinsot::transport::ManeuverRequest paper_request(const std::string& id) {
  return poinsot::tester::paper_request(id, "sc-1", 10.0);
}

namespace {

constexpr double kArcsecPerRad = 206264.80624709636;

// What the monitor's callbacks collect for one manoeuvre, with telemetry at 10 Hz that is the law itself
// (a perfect flight); `flown` may alter each row's flown attitude.
template <class Alter>
Manoeuvre followed(const tp::ManeuverRequest& r, Alter flown) {
  const auto solved = solver::solve(tp::spec_of(r));
  EXPECT_TRUE(solved.ok());
  auto msg = tp::make_reference_profile(solved.value(), r.spacecraft_id, r.request_id, r.epoch_s, 0.0);
  EXPECT_TRUE(msg.ok());
  Manoeuvre m;
  m.spacecraft_id = r.spacecraft_id;
  m.request_id = r.request_id;
  m.request = r;
  m.status = tp::ManeuverStatus{};
  m.status->solve_time_us = 150.0;
  m.status_at = m.request_at + std::chrono::milliseconds(5);
  m.profile_msg = msg.value();
  m.profile = tp::to_solver_profile(msg.value()).value();
  for (int k = 0; k <= 600; ++k) {
    const double t = r.epoch_s + 0.1 * k;
    const solver::KinematicState s = m.profile->at(t - r.epoch_s);
    Row row;
    row.t_s = t;
    row.tm.t_s = t;
    row.tm.q = solver::to_wxyz(s.q);
    row.tm.q_ref = row.tm.q;
    row.tm.w_rad_s = {s.w.x(), s.w.y(), s.w.z()};
    flown(k, row.tm);
    m.rows.push_back(row);
  }
  return m;
}

struct MonitorTester {
  explicit MonitorTester(JudgeLimits l) : limits(l) {}
  void follow(Manoeuvre m) {
    verdicts.push(poinsot::monitor::judge(m, limits));
    judged.push(std::move(m));
  }
  JudgeLimits limits;
  History<Verdict> verdicts;
  History<Manoeuvre> judged;  ///< with the monitor's own reference filled in per row
};

}  // namespace

TEST(MonitorTester, PerfectFlightPassesWithZeroError) {
  MonitorTester t({1e-3, 1e-6});
  t.follow(followed(paper_request("perfect"), [](int, tp::AttitudeTelemetry&) {}));
  POINSOT_ASSERT_HISTORY_SIZE(t.verdicts, 1);
  const Verdict& v = t.verdicts.at(0);
  EXPECT_TRUE(v.pass);
  EXPECT_EQ(v.request_id, "perfect");
  EXPECT_NEAR(v.J_nd, 0.47813, 5e-6);  // NOTES.md §2: the true optimum, which auto returns
  EXPECT_LT(v.terminal_attitude_error_arcsec, 1e-3);
  EXPECT_LT(v.peak_tracking_error_arcsec, 1e-6);
  EXPECT_LT(v.terminal_rate_error_rad_s, 1e-9);
  EXPECT_EQ(v.telemetry_samples, 601U);
  EXPECT_EQ(v.telemetry_lost_estimate, 0);
  EXPECT_TRUE(v.against_request);
  EXPECT_DOUBLE_EQ(v.solve_time_us, 150.0);
  EXPECT_NEAR(v.status_latency_ms, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(v.first_t_s, 10.0);
  EXPECT_DOUBLE_EQ(v.last_t_s, 70.0);
  const nlohmann::json j = poinsot::monitor::to_json(v);
  EXPECT_EQ(j["against"], "request");
  EXPECT_EQ(j["pass"], true);
}

TEST(MonitorTester, TerminalOffsetFailsWithExactlyThatError) {
  MonitorTester t({1.0, 1e-6});
  // The last sample rotated by 2 arcsec about body x: the terminal error is 2 arcsec, over the 1 arcsec bound.
  const double a_rad = 2.0 / kArcsecPerRad;
  t.follow(followed(paper_request("offset"), [&](int k, tp::AttitudeTelemetry& tm) {
    if (k != 600) return;
    const solver::Quat q = solver::from_wxyz(tm.q) * solver::exp_unit(solver::Vec3::UnitX(), a_rad);
    tm.q = solver::to_wxyz(q);
  }));
  t.follow(followed(paper_request("half"), [&](int k, tp::AttitudeTelemetry& tm) {
    if (k != 600) return;
    tm.q = solver::to_wxyz(solver::from_wxyz(tm.q) * solver::exp_unit(solver::Vec3::UnitY(), 0.25 * a_rad));
  }));
  POINSOT_ASSERT_HISTORY_SIZE(t.verdicts, 2);
  EXPECT_FALSE(t.verdicts.at(0).pass);
  EXPECT_NEAR(t.verdicts.at(0).terminal_attitude_error_arcsec, 2.0, 1e-6);
  EXPECT_NEAR(t.verdicts.at(0).peak_tracking_error_arcsec, 2.0, 1e-6);
  EXPECT_TRUE(t.verdicts.at(1).pass);
  EXPECT_NEAR(t.verdicts.at(1).terminal_attitude_error_arcsec, 0.5, 1e-6);
  // The per-row reference the monitor computed: the error is only in the last row.
  const Manoeuvre& m = t.judged.at(0);
  EXPECT_LT(m.rows.at(599).error_rad * kArcsecPerRad, 1e-6);
  EXPECT_NEAR(m.rows.at(600).error_rad * kArcsecPerRad, 2.0, 1e-6);
}

TEST(MonitorTester, SimReferenceMismatchFailsAndGapsAreCounted) {
  MonitorTester t({1.0, 1e-6});
  // The sim's own q_ref 1e-5 rad off the law (the monitor's evaluation): FAIL although the flight is perfect.
  t.follow(followed(paper_request("mismatch"), [](int k, tp::AttitudeTelemetry& tm) {
    if (k == 300) tm.q_ref = solver::to_wxyz(solver::from_wxyz(tm.q) * solver::exp_unit(solver::Vec3::UnitZ(), 1e-5));
  }));
  // Ten samples lost in the middle: estimated from the median spacing.
  Manoeuvre gaps = followed(paper_request("gaps"), [](int, tp::AttitudeTelemetry&) {});
  gaps.rows.erase(gaps.rows.begin() + 100, gaps.rows.begin() + 110);
  t.follow(std::move(gaps));
  POINSOT_ASSERT_HISTORY_SIZE(t.verdicts, 2);
  EXPECT_FALSE(t.verdicts.at(0).pass);
  EXPECT_NEAR(t.verdicts.at(0).reference_mismatch_rad, 1e-5, 1e-9);
  EXPECT_LT(t.verdicts.at(0).terminal_attitude_error_arcsec, 1e-3);
  EXPECT_TRUE(t.verdicts.at(1).pass);
  EXPECT_EQ(t.verdicts.at(1).telemetry_samples, 591U);
  EXPECT_EQ(t.verdicts.at(1).telemetry_lost_estimate, 10);
  EXPECT_EQ(t.verdicts.count([](const Verdict& v) { return v.pass; }), 1U);
}

TEST(MonitorTester, WithoutTheRequestTheProfileEndIsTheTarget) {
  MonitorTester t({1e-3, 1e-6});
  Manoeuvre m = followed(paper_request("no-request"), [](int, tp::AttitudeTelemetry&) {});
  m.request.reset();
  t.follow(std::move(m));
  EXPECT_TRUE(t.verdicts.last().pass);
  EXPECT_FALSE(t.verdicts.last().against_request);
  EXPECT_DOUBLE_EQ(t.verdicts.last().status_latency_ms, -1.0);  // not measured
  EXPECT_EQ(poinsot::monitor::to_json(t.verdicts.last())["against"], "profile end");
}

// ---- Torque against the request's limits (issue 11) ----------------------------------------------------------------
// Expected numbers: rest to rest by 90° about z in 60 s is the plane rotation θ(t) a cubic, so M_z = I3·θ'' peaks at
// the ends at I3·6Φ/T² = 300·6·(π/2)/3600 = 0.785398 N·m, and M_x = M_y = 0 (closed form).

namespace {

constexpr double kPlanePeakNm = 300.0 * 6.0 * (M_PI / 2) / 3600.0;

// The plane rotation flown perfectly by a rigid-body sim that commands the feedforward torque times `torque_scale`.
Manoeuvre plane_followed(double limit_z_Nm, double torque_scale) {
  tp::ManeuverRequest r;
  r.spacecraft_id = "sc-1";
  r.request_id = "plane";
  r.qT = {std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4)};
  r.T_s = 60.0;
  r.inertia_kg_m2 = {100, 0, 0, 0, 200, 0, 0, 0, 300};
  r.limit_torque_Nm = {1.0, 1.0, limit_z_Nm};
  const solver::ManeuverSpec spec = tp::spec_of(r);
  solver::ManeuverSpec unlimited = spec;
  unlimited.actuator_limits = {};  // the planner would refuse a violating one; the monitor must catch it anyway
  const auto solved = solver::solve(unlimited);
  EXPECT_TRUE(solved.ok());
  auto msg = tp::make_reference_profile(solved.value(), r.spacecraft_id, r.request_id, r.epoch_s, 0.0,
                                        tp::PlanContext{spec.vehicle, spec.actuator_limits, false, {}});
  Manoeuvre m;
  m.spacecraft_id = r.spacecraft_id;
  m.request_id = r.request_id;
  m.request = r;
  m.profile_msg = msg.value();
  m.profile = tp::to_solver_profile(msg.value()).value();
  const solver::Mat3 I = spec.vehicle->inertia_kg_m2;
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.1 * k;
    const solver::KinematicState s = m.profile->at(t);
    Row row;
    row.t_s = t;
    row.tm.t_s = t;
    row.tm.q = solver::to_wxyz(s.q);
    row.tm.q_ref = row.tm.q;
    row.tm.w_rad_s = {s.w.x(), s.w.y(), s.w.z()};
    row.tm.eps_cmd_rad_s2 = {s.eps.x(), s.eps.y(), s.eps.z()};
    const solver::Vec3 M = torque_scale * solver::feedforward_torque(I, s.w, s.eps);
    row.tm.torque_cmd_Nm = {M.x(), M.y(), M.z()};
    m.rows.push_back(row);
  }
  return m;
}

}  // namespace

TEST(MonitorTester, TorqueIsJudgedAgainstTheRequestsLimits) {
  MonitorTester t({1e-3, 1e-6});
  t.follow(plane_followed(1.0, 1.0));  // within: 0.785 of 1 N·m
  t.follow(plane_followed(0.7, 1.0));  // the law itself exceeds 0.7 N·m
  t.follow(plane_followed(1.0, 1.3));  // the law is within, but the flown torque is 1.3 × 0.785 = 1.021 N·m
  POINSOT_ASSERT_HISTORY_SIZE(t.verdicts, 3);
  const Verdict& ok = t.verdicts.at(0);
  EXPECT_TRUE(ok.pass);
  EXPECT_TRUE(ok.vehicle);
  ASSERT_TRUE(ok.limit.judged);
  EXPECT_TRUE(ok.limit.ok);
  EXPECT_EQ(ok.limit.worst, "torque_Nm[2]");
  EXPECT_NEAR(ok.limit.worst_ratio, kPlanePeakNm, 1e-9);
  EXPECT_NEAR(ok.limit.law_peak_torque_Nm.z(), kPlanePeakNm, 1e-9);
  EXPECT_NEAR(ok.limit.flown_peak_torque_Nm.z(), kPlanePeakNm, 1e-9);  // the ends are samples
  EXPECT_LT(ok.limit.law_peak_torque_Nm.head<2>().norm(), 1e-12);
  // J_torque = I3²·12Φ²/T³ (the plane rotation's closed form).
  EXPECT_NEAR(ok.J_torque_N2m2s / (300.0 * 300.0 * 12 * (M_PI / 2) * (M_PI / 2) / (60.0 * 60.0 * 60.0)), 1.0, 1e-10);
  const nlohmann::json j = poinsot::monitor::to_json(ok);
  EXPECT_EQ(j["limits"]["ok"], true);
  EXPECT_NEAR(j["limits"]["law_peak_torque_Nm"][2].get<double>(), kPlanePeakNm, 1e-9);

  const Verdict& law = t.verdicts.at(1);
  EXPECT_FALSE(law.pass);
  EXPECT_FALSE(law.limit.ok);
  EXPECT_NEAR(law.limit.worst_ratio, kPlanePeakNm / 0.7, 1e-9);
  EXPECT_LT(law.terminal_attitude_error_arcsec, 1e-3);  // the flight itself was perfect

  const Verdict& flown = t.verdicts.at(2);
  EXPECT_FALSE(flown.pass);
  EXPECT_FALSE(flown.limit.ok);
  EXPECT_NEAR(flown.limit.worst_ratio, 1.3 * kPlanePeakNm, 1e-9);
}

TEST(MonitorTester, NoLimitsNoTorqueVerdict) {
  MonitorTester t({1e-3, 1e-6});
  t.follow(followed(paper_request("plain"), [](int, tp::AttitudeTelemetry&) {}));
  EXPECT_TRUE(t.verdicts.last().pass);
  EXPECT_FALSE(t.verdicts.last().limit.judged);
  EXPECT_FALSE(t.verdicts.last().vehicle);
  EXPECT_FALSE(poinsot::monitor::to_json(t.verdicts.last()).contains("limits"));
}
