#include "judge.hpp"

#include <algorithm>
#include <cmath>

namespace poinsot::monitor {

namespace {
constexpr double kArcsecPerRad = 206264.80624709636;
}

Verdict judge(Manoeuvre& m, const JudgeLimits& limits) {
  const solver::Profile& profile = *m.profile;
  const transport::ReferenceProfile& pm = *m.profile_msg;
  double peak_rad = 0.0, mismatch_rad = 0.0;
  for (Row& r : m.rows) {
    r.ref = profile.at(flight_time(r.tm, pm));
    const solver::Quat q = solver::from_wxyz(r.tm.q);
    r.error_rad = solver::attitude_error_angle_rad(q, r.ref.q);
    r.ref_mismatch_rad = solver::attitude_error_angle_rad(solver::from_wxyz(r.tm.q_ref), r.ref.q);
    peak_rad = std::max(peak_rad, r.error_rad);
    mismatch_rad = std::max(mismatch_rad, r.ref_mismatch_rad);
  }
  // The terminal error is against what was asked for: the request's qT and ωT when the monitor saw the request.
  const Row& last = m.rows.back();
  const solver::KinematicState end = profile.at(profile.T_s());
  const solver::Quat qT = m.request ? solver::from_wxyz(m.request->qT).normalized() : end.q;
  const solver::Vec3 wT =
      m.request ? solver::Vec3(m.request->wT_rad_s[0], m.request->wT_rad_s[1], m.request->wT_rad_s[2]) : end.w;
  std::vector<double> dts;
  dts.reserve(m.rows.size());
  for (std::size_t i = 1; i < m.rows.size(); ++i) dts.push_back(m.rows[i].t_s - m.rows[i - 1].t_s);
  std::sort(dts.begin(), dts.end());
  const double dt = dts.empty() ? 0.0 : dts[dts.size() / 2];
  const long expected = dt > 0.0 ? std::lround((last.t_s - m.rows.front().t_s) / dt) + 1 : 1;

  Verdict v;
  v.spacecraft_id = m.spacecraft_id;
  v.request_id = m.request_id;
  v.method = pm.method;
  v.J_rad2_s3 = pm.J_rad2_s3;
  v.J_nd = pm.J_nd;
  v.T_s = pm.T_s;
  v.peak_eps_rad_s2 = pm.peak_eps_rad_s2;
  if (m.status) v.solve_time_us = m.status->solve_time_us;
  if (m.status && m.request) {
    v.status_latency_ms = std::chrono::duration<double, std::milli>(m.status_at - m.request_at).count();
  }
  v.telemetry_samples = m.rows.size();
  v.telemetry_lost_estimate = std::max(0L, expected - static_cast<long>(m.rows.size()));
  v.peak_tracking_error_arcsec = peak_rad * kArcsecPerRad;
  v.reference_mismatch_rad = mismatch_rad;
  v.terminal_attitude_error_arcsec = solver::attitude_error_angle_rad(solver::from_wxyz(last.tm.q), qT) * kArcsecPerRad;
  v.terminal_rate_error_rad_s = (solver::Vec3(last.tm.w_rad_s[0], last.tm.w_rad_s[1], last.tm.w_rad_s[2]) - wT).norm();
  v.terminal_error_bound_arcsec = limits.terminal_error_bound_arcsec;
  v.against_request = m.request.has_value();
  v.first_t_s = m.rows.front().t_s;
  v.last_t_s = last.t_s;
  v.pass = v.terminal_attitude_error_arcsec <= limits.terminal_error_bound_arcsec &&
           mismatch_rad <= limits.reference_tolerance_rad;
  return v;
}

Verdict judge_stop(Manoeuvre& m, const JudgeLimits& limits) {
  Verdict v;
  if (m.profile && m.profile_msg && !m.rows.empty()) {
    v = judge(m, limits);
  } else {
    v.spacecraft_id = m.spacecraft_id;
    v.request_id = m.request_id;
    if (m.profile_msg) {
      v.method = m.profile_msg->method;
      v.J_rad2_s3 = m.profile_msg->J_rad2_s3;
      v.J_nd = m.profile_msg->J_nd;
      v.T_s = m.profile_msg->T_s;
      v.peak_eps_rad_s2 = m.profile_msg->peak_eps_rad_s2;
    }
    v.flown = false;
  }
  const transport::ManeuverCommand& c = *m.stop_command;
  v.outcome = c.kind == transport::CommandKind::abort ? "aborted" : "cancelled";
  v.command_id = c.command_id;
  v.terminal_attitude_error_arcsec = -1.0;
  v.terminal_rate_error_rad_s = -1.0;
  v.terminal_error_bound_arcsec = limits.terminal_error_bound_arcsec;
  v.hold_samples = m.hold_rows.size();
  if (!m.hold_rows.empty()) {
    const solver::Quat q0 = solver::from_wxyz(m.hold_rows.front().q);
    v.hold_q = m.hold_rows.front().q;
    v.stopped_at_s = m.hold_rows.front().t_s;
    for (const transport::AttitudeTelemetry& t : m.hold_rows) {
      v.hold_drift_rad = std::max(v.hold_drift_rad, solver::attitude_error_angle_rad(solver::from_wxyz(t.q), q0));
      v.hold_rate_rad_s = std::max(v.hold_rate_rad_s, solver::Vec3(t.w_rad_s[0], t.w_rad_s[1], t.w_rad_s[2]).norm());
      v.hold_eps_rad_s2 = std::max(v.hold_eps_rad_s2,
                                   solver::Vec3(t.eps_cmd_rad_s2[0], t.eps_cmd_rad_s2[1], t.eps_cmd_rad_s2[2]).norm());
    }
  }
  const bool held = v.hold_drift_rad <= limits.hold_tolerance_rad && v.hold_rate_rad_s <= limits.hold_tolerance_rad &&
                    v.hold_eps_rad_s2 <= limits.hold_tolerance_rad;
  // Never flown: nothing to hold (an idle sim may still coast from an earlier manoeuvre); the monitor judges that
  // only once the sim's clock is past the epoch without a sample of it.
  v.pass = !v.flown || (!m.hold_rows.empty() && held && v.reference_mismatch_rad <= limits.reference_tolerance_rad);
  return v;
}

nlohmann::json to_json(const Verdict& v) {
  nlohmann::json j = {{"spacecraft_id", v.spacecraft_id},
                      {"request_id", v.request_id},
                      {"pass", v.pass},
                      {"method", v.method},
                      {"J_rad2_s3", v.J_rad2_s3},
                      {"J_nd", v.J_nd},
                      {"T_s", v.T_s},
                      {"peak_eps_rad_s2", v.peak_eps_rad_s2},
                      {"solve_time_us", v.solve_time_us},
                      {"status_latency_ms", v.status_latency_ms},
                      {"telemetry_samples", v.telemetry_samples},
                      {"telemetry_lost_estimate", v.telemetry_lost_estimate},
                      {"peak_tracking_error_arcsec", v.peak_tracking_error_arcsec},
                      {"reference_mismatch_rad", v.reference_mismatch_rad},
                      {"terminal_attitude_error_arcsec", v.terminal_attitude_error_arcsec},
                      {"terminal_rate_error_rad_s", v.terminal_rate_error_rad_s},
                      {"terminal_error_bound_arcsec", v.terminal_error_bound_arcsec},
                      {"against", v.against_request ? "request" : "profile end"}};
  if (v.outcome != "completed") {
    j["outcome"] = v.outcome;
    j["command_id"] = v.command_id;
    j["flown"] = v.flown;
    j["stopped_at_s"] = v.stopped_at_s;
    j["hold_samples"] = v.hold_samples;
    j["hold_q"] = v.hold_q;
    j["hold_drift_rad"] = v.hold_drift_rad;
    j["hold_rate_rad_s"] = v.hold_rate_rad_s;
    j["hold_eps_rad_s2"] = v.hold_eps_rad_s2;
  } else {
    j["outcome"] = v.outcome;
  }
  return j;
}

}  // namespace poinsot::monitor
