#include "judge.hpp"

#include <algorithm>
#include <cmath>

#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::monitor {

namespace {
constexpr double kArcsecPerRad = 206264.80624709636;

double norm3(const std::array<double, 3>& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

void consider(LimitVerdict& l, const char* name, double peak, double limit, double tolerance) {
  if (!(limit > 0.0)) return;
  const double ratio = peak / limit;
  if (ratio > l.worst_ratio) {
    l.worst_ratio = ratio;
    l.worst = name;
  }
  if (ratio > 1.0 + tolerance) l.ok = false;
}

LimitVerdict judge_limits(const Manoeuvre& m, const std::optional<solver::Vehicle>& vehicle) {
  LimitVerdict l;
  l.limits = m.request ? transport::limits_of(*m.request) : transport::limits_of(*m.profile_msg);
  l.judged = l.limits.any();
  if (!l.judged) return l;
  const solver::LimitCheck law = solver::check_limits(*m.profile, vehicle ? &*vehicle : nullptr, l.limits);
  if (vehicle) l.law_peak_torque_Nm = solver::torque_summary(*m.profile, *vehicle).peak_axis_Nm;
  l.law_peak_rate_rad_s = m.profile->peak_w_rad_s();
  l.law_peak_accel_rad_s2 = m.profile->peak_eps_rad_s2();
  for (const Row& r : m.rows) {
    for (int k = 0; k < 3; ++k) {
      l.flown_peak_torque_Nm[k] =
          std::max(l.flown_peak_torque_Nm[k], std::abs(r.tm.torque_cmd_Nm[static_cast<std::size_t>(k)]));
    }
    l.flown_peak_rate_rad_s = std::max(l.flown_peak_rate_rad_s, norm3(r.tm.w_rad_s));
    l.flown_peak_accel_rad_s2 = std::max(l.flown_peak_accel_rad_s2, norm3(r.tm.eps_cmd_rad_s2));
  }
  // The law: the solver's dense check. A torque limit without an inertia cannot be judged (check_limits skips it;
  // the planner rejects such a request): FAIL.
  if (!law.ok()) l.ok = false;
  if (law.worst_ratio > l.worst_ratio) {
    l.worst_ratio = law.worst_ratio;
    l.worst = solver::to_string(law.worst);
  }
  if (l.limits.torque_Nm.maxCoeff() > 0.0 && !vehicle) l.ok = false;
  // As flown, at the telemetry samples (a kinematic sim commands no torque: zero).
  const char* torque_names[] = {"torque_Nm[0]", "torque_Nm[1]", "torque_Nm[2]"};
  for (int k = 0; k < 3; ++k) {
    consider(l, torque_names[k], l.flown_peak_torque_Nm[k], l.limits.torque_Nm[k], kFlownLimitTolerance);
  }
  consider(l, "rate_rad_s", l.flown_peak_rate_rad_s, l.limits.rate_rad_s, kFlownLimitTolerance);
  consider(l, "accel_rad_s2", l.flown_peak_accel_rad_s2, l.limits.accel_rad_s2, kFlownLimitTolerance);
  return l;
}

nlohmann::json vec_json(const solver::Vec3& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}
}  // namespace

Verdict judge(Manoeuvre& m, const JudgeLimits& limits) {
  const solver::Profile& profile = *m.profile;
  const transport::ReferenceProfile& pm = *m.profile_msg;
  double peak_rad = 0.0, mismatch_rad = 0.0;
  for (Row& r : m.rows) {
    r.ref = profile.at(r.t_s - pm.epoch_s);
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
  const std::optional<solver::Vehicle> vehicle = transport::vehicle_from(pm.inertia_kg_m2);
  v.vehicle = vehicle.has_value();
  if (vehicle) v.J_torque_N2m2s = solver::torque_summary(profile, *vehicle).J_torque;
  v.min_T = pm.min_T;
  v.binding_limit = pm.binding_limit;
  v.limit = judge_limits(m, vehicle);
  v.pass = v.terminal_attitude_error_arcsec <= limits.terminal_error_bound_arcsec &&
           mismatch_rad <= limits.reference_tolerance_rad && v.limit.ok;
  return v;
}

nlohmann::json to_json(const Verdict& v) {
  nlohmann::json out = {{"spacecraft_id", v.spacecraft_id},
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
  if (v.vehicle) out["J_torque_N2m2s"] = v.J_torque_N2m2s;
  if (v.min_T) {
    out["min_T"] = true;
    out["binding_limit"] = v.binding_limit;
  }
  if (v.limit.judged) {
    const LimitVerdict& l = v.limit;
    nlohmann::json limits = nlohmann::json::object();
    if (l.limits.torque_Nm.maxCoeff() > 0.0) limits["torque_Nm"] = vec_json(l.limits.torque_Nm);
    if (l.limits.rate_rad_s > 0.0) limits["rate_rad_s"] = l.limits.rate_rad_s;
    if (l.limits.accel_rad_s2 > 0.0) limits["accel_rad_s2"] = l.limits.accel_rad_s2;
    out["limits"] = {{"ok", l.ok},
                     {"given", std::move(limits)},
                     {"worst", l.worst},
                     {"worst_ratio", l.worst_ratio},
                     {"law_peak_torque_Nm", vec_json(l.law_peak_torque_Nm)},
                     {"flown_peak_torque_Nm", vec_json(l.flown_peak_torque_Nm)},
                     {"law_peak_rate_rad_s", l.law_peak_rate_rad_s},
                     {"flown_peak_rate_rad_s", l.flown_peak_rate_rad_s},
                     {"law_peak_accel_rad_s2", l.law_peak_accel_rad_s2},
                     {"flown_peak_accel_rad_s2", l.flown_peak_accel_rad_s2}};
  }
  return out;
}

}  // namespace poinsot::monitor
