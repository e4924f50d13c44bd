// sim::Stepper under the Tester harness: profiles offered, steps driven; every telemetry sample and completion
// report recorded and asserted on as histories. No participant, no wall clock.
// Expected numbers: open-loop RK4 at 100 Hz of the paper's case lands on the request's end state to far below an
// arcsec (the demo measures 7e-9 arcsec); a constant disturbance d adds exactly d·T to the terminal rate (ω' = ε + d,
// integrated exactly by RK4's Simpson weights); telemetry at 10 Hz over 60 s is 601 samples plus the terminal one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "flight.hpp"
#include "poinsot/transport/profile_codec.hpp"
#include "tester.hpp"

namespace tp = poinsot::transport;
namespace solver = poinsot::solver;
using poinsot::sim::Flight;
using poinsot::sim::ManeuverReport;
using poinsot::sim::SimConfig;
using poinsot::sim::State;
using poinsot::sim::Stepper;
using poinsot::sim::Telemetry;
using poinsot::tester::History;

static poinsot::transport::ManeuverRequest paper_request(const std::string& id, double epoch_s) {
  return poinsot::tester::paper_request(id, "sc-1", epoch_s);
}

namespace {

solver::Vec3 vec(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

// As the sim's profile callback builds it: the decoded profile plus the request's states.
Flight flight_for(const tp::ManeuverRequest& r) {
  auto msg =
      tp::make_reference_profile(solver::solve(tp::spec_of(r)).value(), r.spacecraft_id, r.request_id, r.epoch_s, 0.0);
  Flight f{msg.value(), tp::to_solver_profile(msg.value()).value(), std::nullopt, std::nullopt, std::nullopt};
  f.initial = State{solver::from_wxyz(r.q0).normalized(), vec(r.w0_rad_s)};
  f.qT = solver::from_wxyz(r.qT).normalized();
  f.wT = vec(r.wT_rad_s);
  return f;
}

struct SimTester {
  explicit SimTester(const SimConfig& c, double t0_s = 0.0) : stepper(c, t0_s) {}
  /// Steps until `n` manoeuvres completed (bounded: at most max_steps).
  void fly(int n, int max_steps = 100000) {
    for (int i = 0; i < max_steps && static_cast<int>(reports.size()) < n; ++i) record(stepper.step());
  }
  void record(const poinsot::sim::StepOutput& out) {
    if (out.sample) telemetry.push(*out.sample);
    if (out.final_sample) telemetry.push(*out.final_sample);
    if (out.completed) reports.push(*out.completed);
  }
  Stepper stepper;
  History<Telemetry> telemetry;
  History<ManeuverReport> reports;
};

}  // namespace

TEST(SimTester, OpenLoopFlightMeetsTheRequestedEndState) {
  SimTester t(SimConfig{}, 100.0);
  EXPECT_TRUE(t.stepper.offer(flight_for(paper_request("r1", 100.0))));  // due: starts with the next step
  EXPECT_DOUBLE_EQ(t.stepper.t_s(), 100.0);
  t.fly(1);
  POINSOT_ASSERT_HISTORY_SIZE(t.reports, 1);
  const ManeuverReport& r = t.reports.at(0);
  EXPECT_EQ(r.request_id, "r1");
  EXPECT_LT(r.terminal_attitude_error_arcsec, 1e-6);
  EXPECT_LT(r.terminal_rate_error_rad_s, 1e-12);
  EXPECT_EQ(r.steps, 6000U);  // 60 s at 100 Hz, the last step landing on T
  EXPECT_FALSE(t.stepper.flying());
  EXPECT_NEAR(t.stepper.t_s(), 160.0, 1e-9);

  // Telemetry: 10 Hz from the initial state (t = epoch) to t = epoch + T - 0.1 s, then the terminal sample at
  // t = epoch + T, repeated (the demo's "601 telemetry samples, t = 0.000 .. 60.000 s").
  POINSOT_ASSERT_HISTORY_SIZE(t.telemetry, 601);
  EXPECT_EQ(r.telemetry_samples, 601U);
  const Telemetry& first = t.telemetry.at(0);
  EXPECT_DOUBLE_EQ(first.msg.t_s, 100.0);
  EXPECT_EQ(first.msg.request_id, "r1");
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(first.msg.q[k], paper_request("", 0).q0[k], 1e-15);
  EXPECT_EQ(first.repeats, 1);
  const Telemetry& last = t.telemetry.last();
  EXPECT_NEAR(last.msg.t_s, 160.0, 1e-9);
  EXPECT_EQ(last.repeats, 3);  // final_sample_repeats
  EXPECT_NEAR(t.telemetry.at(599).msg.t_s, 159.9, 1e-9);
  EXPECT_EQ(t.telemetry.count([](const Telemetry& s) { return s.msg.attitude_error_rad > 1e-9; }), 0U);
}

TEST(SimTester, ConstantDisturbanceAddsExactlyDTimesTToTheTerminalRate) {
  SimConfig c;
  c.disturbance_rad_s2 = {1e-6, 0.0, 0.0};
  SimTester t(c);
  t.stepper.offer(flight_for(paper_request("disturbed", 0.0)));
  t.fly(1);
  POINSOT_ASSERT_HISTORY_SIZE(t.reports, 1);
  EXPECT_NEAR(t.reports.at(0).terminal_rate_error_rad_s, 1e-6 * 60.0, 1e-12);
  // The attitude drifts too (about d·T²/2 = 1.8e-3 rad ≈ 371 arcsec for a small-angle drift): far over a bound.
  EXPECT_GT(t.reports.at(0).terminal_attitude_error_arcsec, 100.0);
  // Feedback on the same disturbance holds the tracking error far lower.
  c.feedback = true;
  SimTester fb(c);
  fb.stepper.offer(flight_for(paper_request("fb", 0.0)));
  fb.fly(1);
  EXPECT_LT(fb.reports.at(0).peak_tracking_error_arcsec, 0.1 * t.reports.at(0).peak_tracking_error_arcsec);
}

TEST(SimTester, LaterProfileTakesOverAtItsEpoch) {
  SimTester t(SimConfig{});
  t.stepper.offer(flight_for(paper_request("first", 0.0)));
  for (int i = 0; i < 1000; ++i) t.record(t.stepper.step());                // 10 s flown
  EXPECT_TRUE(t.stepper.offer(flight_for(paper_request("second", 30.0))));  // queued for its epoch
  EXPECT_EQ(t.stepper.queued(), 1U);
  t.fly(1);
  // The first never completes: the second replaced it at t = 30 s, and completes at 30 + 60 s.
  POINSOT_ASSERT_HISTORY_SIZE(t.reports, 1);
  EXPECT_EQ(t.reports.at(0).request_id, "second");
  EXPECT_NEAR(t.stepper.t_s(), 90.0, 1e-9);
  std::size_t switch_at = 0;
  for (std::size_t i = 0; i < t.telemetry.size(); ++i) {
    if (t.telemetry.at(i).msg.request_id == "second") {
      switch_at = i;
      break;
    }
  }
  EXPECT_NEAR(t.telemetry.at(switch_at).msg.t_s, 30.0, 1e-9);
  EXPECT_EQ(t.telemetry.at(switch_at - 1).msg.request_id, "first");
  EXPECT_EQ(t.telemetry.count([](const Telemetry& s) { return s.msg.request_id == "first"; }), 300U);  // 0..29.9 s
}

// ---- Rigid-body mode (issue 11) -------------------------------------------------------------------------------------
// Expected numbers: with the exact feedforward torque M = I·ε + ω × Iω, Euler's equations I·ω' + ω × Iω = M have the
// profile itself as their solution, so open loop lands on the request's end state to RK4's error (measured ~1e-8
// arcsec at 100 Hz); a plant inertia 10% off the planned one does not (the torque is then wrong by 10%: arcminutes).

namespace {

// The paper's attitudes and rates, a vehicle with products of inertia, a 0.5 N·m torque limit and minimum T, as the
// planner solves such a request (tp::spec_of, solve_min_T, make_reference_profile with the plan's context).
tp::ManeuverRequest vehicle_request(const std::string& id, const std::string& method) {
  tp::ManeuverRequest r = paper_request(id, 0.0);
  r.method = method;
  r.inertia_kg_m2 = {120, -4, 2.5, -4, 210, -7, 2.5, -7, 290};
  r.limit_torque_Nm = {0.5, 0.5, 0.5};
  r.min_T = true;
  r.T_max_s = 600;
  return r;
}

Flight planned_flight(const tp::ManeuverRequest& r) {
  const solver::ManeuverSpec spec = tp::spec_of(r);
  const auto method = solver::method_from_string(r.method);
  const auto found = solver::solve_min_T(spec, solver::SolveOptions{.method = *method},
                                         solver::MinTOptions{.T_max_s = tp::T_max_of(r)});
  EXPECT_TRUE(found.ok()) << found.error().message();
  auto msg = tp::make_reference_profile(found->profile, r.spacecraft_id, r.request_id, r.epoch_s, 0.0,
                                        tp::PlanContext{spec.vehicle, spec.actuator_limits, true, found->binding});
  EXPECT_TRUE(msg.ok());
  Flight f{msg.value(), tp::to_solver_profile(msg.value()).value(), std::nullopt, std::nullopt, std::nullopt};
  f.initial = State{solver::from_wxyz(r.q0).normalized(), vec(r.w0_rad_s)};
  f.qT = solver::from_wxyz(r.qT).normalized();
  f.wT = vec(r.wT_rad_s);
  return f;
}

SimConfig rigid_config() {
  SimConfig c;
  c.dynamics = "rigid_body";
  return c;
}

}  // namespace

TEST(SimTester, RigidBodyOpenLoopWithTheExactTorqueReproducesTheProfile) {
  for (const char* method : {"optimal_torque", "auto"}) {
    SCOPED_TRACE(method);
    const Flight f = planned_flight(vehicle_request("rigid", method));
    const double T = f.msg.T_s;
    EXPECT_TRUE(f.msg.min_T);
    EXPECT_EQ(f.msg.binding_limit.rfind("torque_Nm[", 0), 0U) << f.msg.binding_limit;
    const solver::Mat3 I = tp::vehicle_from(f.msg.inertia_kg_m2)->inertia_kg_m2;
    const solver::Profile profile = f.profile;
    SimTester t(rigid_config());
    t.stepper.offer(f);
    t.fly(1, 1000000);
    POINSOT_ASSERT_HISTORY_SIZE(t.reports, 1);
    const ManeuverReport& r = t.reports.at(0);
    EXPECT_LT(r.terminal_attitude_error_arcsec, 1e-3);
    EXPECT_LT(r.terminal_rate_error_rad_s, 1e-9);
    EXPECT_LT(r.peak_tracking_error_arcsec, 1e-3);
    EXPECT_EQ(r.steps, static_cast<std::uint64_t>(std::ceil(T * 100.0 - 1e-9)));
    // The commanded torque is the profile's feedforward torque at each sample, within the 0.5 N·m limit, and the
    // limit binds (minimum T: some axis reaches it to the search's 0.1%).
    double peak = 0.0;
    for (const Telemetry& s : t.telemetry.all()) {
      const solver::KinematicState x = profile.at(s.msg.t_s - f.msg.epoch_s);
      const solver::Vec3 M = solver::feedforward_torque(I, x.w, x.eps);
      EXPECT_LT((vec(s.msg.torque_cmd_Nm) - M).norm(), 1e-12) << s.msg.t_s;
      peak = std::max(peak, vec(s.msg.torque_cmd_Nm).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(peak, 0.5);
    EXPECT_GT(peak, 0.5 * 0.99);  // sampled at 10 Hz: within 1% of the continuous peak
    std::printf("%s: T = %.4f s, terminal error %.3g arcsec, rate error %.3g rad/s, peak torque %.6f N m\n", method, T,
                r.terminal_attitude_error_arcsec, r.terminal_rate_error_rad_s, peak);
  }
}

TEST(SimTester, RigidBodyIntegratesEulerNotTheKinematics) {
  // A plant 10% heavier than planned gets 10% too little acceleration from the same torque.
  const Flight f = planned_flight(vehicle_request("heavy", "optimal_torque"));
  SimConfig c = rigid_config();
  const auto& I = f.msg.inertia_kg_m2;
  for (double v : I) c.inertia_kg_m2.push_back(1.1 * v);
  SimTester heavy(c);
  heavy.stepper.offer(f);
  heavy.fly(1, 1000000);
  POINSOT_ASSERT_HISTORY_SIZE(heavy.reports, 1);
  EXPECT_GT(heavy.reports.at(0).terminal_attitude_error_arcsec, 60.0);
  // Feedback (torque-level, on the planned inertia) brings it back to the reference.
  c.feedback = true;
  SimTester fb(c);
  fb.stepper.offer(f);
  fb.fly(1, 1000000);
  EXPECT_LT(fb.reports.at(0).peak_tracking_error_arcsec, 0.2 * heavy.reports.at(0).peak_tracking_error_arcsec);
  // A spherical inertia k·E has ω × Iω = 0: rigid body and kinematics are the same ODE, so the same flight.
  SimConfig sphere = rigid_config();
  sphere.inertia_kg_m2 = {7.0, 7.0, 7.0};
  SimTester rigid(sphere), kinematic(SimConfig{});
  rigid.stepper.offer(flight_for(paper_request("sphere", 0.0)));
  kinematic.stepper.offer(flight_for(paper_request("sphere", 0.0)));
  rigid.fly(1);
  kinematic.fly(1);
  ASSERT_EQ(rigid.telemetry.size(), kinematic.telemetry.size());
  for (std::size_t i = 0; i < rigid.telemetry.size(); ++i) {
    const auto& a = rigid.telemetry.at(i).msg;
    const auto& b = kinematic.telemetry.at(i).msg;
    EXPECT_LT(solver::attitude_error_angle_rad(solver::from_wxyz(a.q), solver::from_wxyz(b.q)), 1e-13);
    EXPECT_LT((vec(a.torque_cmd_Nm) - 7.0 * vec(b.eps_cmd_rad_s2)).norm(), 1e-13);
    EXPECT_EQ(b.torque_cmd_Nm, (std::array<double, 3>{0, 0, 0}));  // the kinematic sim commands no torque
  }
}

TEST(SimTester, RigidBodyWithoutAnyInertiaIsRefused) {
  const tp::ReferenceProfile none = flight_for(paper_request("none", 0.0)).msg;
  EXPECT_FALSE(poinsot::sim::refusal(rigid_config(), none).empty());
  EXPECT_TRUE(poinsot::sim::refusal(SimConfig{}, none).empty());
  SimConfig c = rigid_config();
  c.inertia_kg_m2 = {1, 2, 2.5};
  EXPECT_TRUE(poinsot::sim::refusal(c, none).empty());
  EXPECT_TRUE(poinsot::sim::configured_inertia(c).ok());
  c.inertia_kg_m2 = {1, 2};
  EXPECT_FALSE(poinsot::sim::configured_inertia(c).ok());
  c.inertia_kg_m2 = {1, 1, 3};  // triangle inequality
  EXPECT_EQ(poinsot::sim::configured_inertia(c).error().code(), solver::ErrorCode::bad_inertia);
}

TEST(SimTester, IdleStepperPublishesItsRestingState) {
  SimTester t(SimConfig{});
  for (int i = 0; i < 100; ++i) t.record(t.stepper.step());  // 1 s idle at 100 Hz
  POINSOT_ASSERT_HISTORY_SIZE(t.telemetry, 10);
  EXPECT_TRUE(t.reports.empty());
  EXPECT_TRUE(t.telemetry.last().msg.request_id.empty());
  EXPECT_EQ(t.telemetry.last().msg.q, t.telemetry.last().msg.q_ref);
}

// Issue 13: sequencing by epoch, cancel / abort and hold, a clock that never goes back.
namespace {
// The paper's manoeuvre flown back: from its end state to its start state.
tp::ManeuverRequest reverse_request(const std::string& id, double epoch_s) {
  tp::ManeuverRequest r = paper_request(id, epoch_s);
  std::swap(r.q0, r.qT);
  std::swap(r.w0_rad_s, r.wT_rad_s);
  return r;
}
bool non_decreasing(const History<Telemetry>& h) {
  for (std::size_t i = 1; i < h.size(); ++i) {
    if (h.at(i).msg.t_s < h.at(i - 1).msg.t_s) return false;
  }
  return true;
}
}  // namespace

TEST(SimTester, TwoManoeuvresQueuedByEpochFlyBackToBack) {
  SimTester t(SimConfig{}, 95.0);
  // Offered out of order: the queue is by epoch.
  EXPECT_TRUE(t.stepper.offer(flight_for(reverse_request("second", 160.0))));
  EXPECT_TRUE(t.stepper.offer(flight_for(paper_request("first", 100.0))));
  EXPECT_EQ(t.stepper.queued(), 2U);
  EXPECT_FALSE(t.stepper.offer(flight_for(paper_request("first", 100.0))));  // a re-delivered sample
  t.fly(2, 200000);
  POINSOT_ASSERT_HISTORY_SIZE(t.reports, 2);
  EXPECT_EQ(t.reports.at(0).request_id, "first");
  EXPECT_EQ(t.reports.at(1).request_id, "second");
  EXPECT_NEAR(t.reports.at(0).t_end_s, 160.0, 1e-9);
  EXPECT_NEAR(t.reports.at(1).t_end_s, 220.0, 1e-9);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(t.reports.at(i).steps, 6000U);
    EXPECT_LT(t.reports.at(i).terminal_attitude_error_arcsec, 1e-6);
    EXPECT_LT(t.reports.at(i).terminal_rate_error_rad_s, 1e-12);
  }
  // Idle 95..100 s (50 samples), then both flights; time never goes back.
  EXPECT_TRUE(non_decreasing(t.telemetry));
  EXPECT_DOUBLE_EQ(t.telemetry.at(0).msg.t_s, 95.0);
  EXPECT_TRUE(t.telemetry.at(49).msg.request_id.empty());
  EXPECT_EQ(t.telemetry.at(50).msg.request_id, "first");
  EXPECT_NEAR(t.telemetry.at(50).msg.t_s, 100.0, 1e-9);
  std::size_t second_at = 0;
  while (t.telemetry.at(second_at).msg.request_id != "second") ++second_at;
  EXPECT_NEAR(t.telemetry.at(second_at).msg.t_s, 160.0, 1e-9);
  EXPECT_FALSE(t.stepper.flying());
  EXPECT_NEAR(t.stepper.t_s(), 220.0, 1e-9);
}

TEST(SimTester, CancelDropsAQueuedProfileAndAbortStopsTheFlightThenHolds) {
  SimTester t(SimConfig{});
  t.stepper.offer(flight_for(paper_request("flying", 0.0)));
  t.stepper.offer(flight_for(reverse_request("queued", 60.0)));
  for (int i = 0; i < 2000; ++i) t.record(t.stepper.step());  // 20 s flown
  EXPECT_FALSE(t.stepper.cancel("queued").has_value());       // not flying: dropped from the queue
  EXPECT_EQ(t.stepper.queued(), 0U);
  EXPECT_FALSE(t.stepper.offer(flight_for(reverse_request("queued", 60.0))));  // cancelled: never again
  const auto stopped = t.stepper.abort();
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ(stopped->request_id, "flying");
  EXPECT_EQ(stopped->stopped_by, "abort");
  EXPECT_NEAR(stopped->t_end_s, 20.0, 1e-9);
  EXPECT_EQ(stopped->steps, 2000U);
  EXPECT_FALSE(t.stepper.flying());
  const std::size_t before = t.telemetry.size();
  for (int i = 0; i < 10000; ++i) t.record(t.stepper.step());  // 100 s of hold
  EXPECT_TRUE(t.reports.empty());                              // neither completes
  POINSOT_ASSERT_HISTORY_SIZE(t.telemetry, before + 1000);
  const solver::Quat hold = stopped->hold_q;
  for (std::size_t i = before; i < t.telemetry.size(); ++i) {
    const tp::AttitudeTelemetry& m = t.telemetry.at(i).msg;
    EXPECT_TRUE(m.request_id.empty());
    EXPECT_LT(solver::attitude_error_angle_rad(solver::from_wxyz(m.q), hold), 1e-12);
    EXPECT_EQ(vec(m.w_rad_s).norm(), 0.0);
    EXPECT_EQ(vec(m.eps_cmd_rad_s2).norm(), 0.0);
  }
  // The hold is where the flight was at t = 20 s: the profile's attitude there (open loop, to RK4 accuracy).
  const Flight f = flight_for(paper_request("flying", 0.0));
  EXPECT_LT(solver::attitude_error_angle_rad(hold, f.profile.at(20.0).q) * 206264.8, 1e-6);
  EXPECT_TRUE(non_decreasing(t.telemetry));
}

TEST(SimTester, LateProfileStartsPartWayAndAnEndedOneIsRefused) {
  SimTester late(SimConfig{}, 30.0);
  EXPECT_TRUE(late.stepper.offer(flight_for(paper_request("late", 0.0))));
  late.fly(1);
  POINSOT_ASSERT_HISTORY_SIZE(late.reports, 1);
  EXPECT_EQ(late.reports.at(0).steps, 3000U);  // the remaining 30 s
  EXPECT_LT(late.reports.at(0).terminal_attitude_error_arcsec, 1e-6);
  EXPECT_DOUBLE_EQ(late.telemetry.at(0).msg.t_s, 30.0);

  SimTester ended(SimConfig{}, 60.0);
  EXPECT_FALSE(ended.stepper.offer(flight_for(paper_request("ended", 0.0))));
  EXPECT_EQ(ended.stepper.queued(), 0U);
}
