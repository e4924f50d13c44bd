#include "poinsot/transport/profile_codec.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "poinsot/solver/method.hpp"
#include "poinsot/solver/quaternion.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::transport {
namespace {

ProfileSample sample_at(const solver::Profile& p, double t_s) {
  const solver::KinematicState s = p.at(t_s);
  return {t_s, solver::to_wxyz(s.q), {s.w.x(), s.w.y(), s.w.z()}, {s.eps.x(), s.eps.y(), s.eps.z()}};
}

Vector3 arr(const solver::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

// The 13 numbers of a torque law that are not its inertia (TorqueLawParameters' first 13).
constexpr std::size_t kTorqueTrajectoryParameters = 13;
static_assert(kTorqueTrajectoryParameters <= kMaxLawParameters);
static_assert(solver::TorqueLawParameters::kCount == kTorqueTrajectoryParameters + 6);

}  // namespace

std::optional<solver::Vehicle> vehicle_from(const Matrix3& inertia_kg_m2) noexcept {
  bool any = false;
  for (double v : inertia_kg_m2) any = any || v != 0.0;
  if (!any) return std::nullopt;
  solver::Vehicle vehicle;
  for (std::size_t k = 0; k < inertia_kg_m2.size(); ++k) {
    vehicle.inertia_kg_m2(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3)) = inertia_kg_m2[k];
  }
  return vehicle;
}

Matrix3 to_matrix3(const solver::Mat3& m) noexcept {
  Matrix3 out{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out[static_cast<std::size_t>(3 * row + col)] = m(row, col);
  }
  return out;
}

solver::ActuatorLimits limits_of(const ManeuverRequest& r) noexcept {
  return {{r.limit_torque_Nm[0], r.limit_torque_Nm[1], r.limit_torque_Nm[2]}, r.limit_rate_rad_s, r.limit_accel_rad_s2};
}

solver::ActuatorLimits limits_of(const ReferenceProfile& p) noexcept {
  return {{p.limit_torque_Nm[0], p.limit_torque_Nm[1], p.limit_torque_Nm[2]}, p.limit_rate_rad_s, p.limit_accel_rad_s2};
}

double T_max_of(const ManeuverRequest& r) noexcept {
  return r.T_max_s != 0.0 ? r.T_max_s : solver::MinTOptions{}.T_max_s;
}

solver::ManeuverSpec spec_of(const ManeuverRequest& r) noexcept {
  solver::ManeuverSpec spec;
  spec.q0 = solver::from_wxyz(r.q0);
  spec.w0_rad_s = {r.w0_rad_s[0], r.w0_rad_s[1], r.w0_rad_s[2]};
  spec.qT = solver::from_wxyz(r.qT);
  spec.wT_rad_s = {r.wT_rad_s[0], r.wT_rad_s[1], r.wT_rad_s[2]};
  spec.T_s = r.min_T ? T_max_of(r) : r.T_s;
  spec.vehicle = vehicle_from(r.inertia_kg_m2);
  spec.actuator_limits = limits_of(r);
  return spec;
}

Result<ReferenceProfile> make_reference_profile(const solver::VerifiedProfile& profile, std::string spacecraft_id,
                                                std::string request_id, double epoch_s, double sample_period_s,
                                                const PlanContext& context) {
  if (!std::isfinite(sample_period_s) || sample_period_s < 0.0) {
    return Error(ErrorCode::invalid_argument, "sample_period_s must be finite and >= 0");
  }
  ReferenceProfile m;
  m.spacecraft_id = std::move(spacecraft_id);
  m.request_id = std::move(request_id);
  m.method = std::string(solver::to_string(profile.method()));
  m.epoch_s = epoch_s;
  m.T_s = profile.T_s();
  m.J_rad2_s3 = profile.J();
  m.J_nd = profile.J_nd();
  m.peak_eps_rad_s2 = profile.peak_eps_rad_s2();
  m.peak_w_rad_s = profile.peak_w_rad_s();
  m.bc_residual = profile.bc_residual();
  std::optional<solver::Vehicle> vehicle = context.vehicle;
  if (const auto* torque = std::get_if<solver::TorqueLaw>(&profile.law())) {
    const solver::TorqueLawParameters p = torque->parameters();
    m.law_kind = kLawTorque;
    std::copy_n(p.values.begin(), kTorqueTrajectoryParameters, m.law_parameters.begin());
    m.law_parameter_count = static_cast<std::uint8_t>(kTorqueTrajectoryParameters);
    // The request's tensor when known (the receiver then rebuilds the solver's dimensionless inertia bit for bit);
    // else the law's own, equal to rounding.
    if (!vehicle) vehicle = solver::Vehicle{torque->inertia * torque->scale_kg_m2};
  } else {
    const solver::LawParameters law = profile.parameters();
    m.law_kind = law.kind == solver::LawKind::conical ? kLawConical : kLawExtremal;
    m.law_parameters = law.values;
    m.law_parameter_count = static_cast<std::uint8_t>(law.count);
  }
  if (vehicle) {
    // The solver symmetrises the tensor it validates (exact for a symmetric one); the message carries what it used.
    if (const auto valid = solver::validate_vehicle(*vehicle); valid.ok()) vehicle = valid.value();
    const solver::TorqueSummary t = solver::torque_summary(profile, *vehicle);
    m.inertia_kg_m2 = to_matrix3(vehicle->inertia_kg_m2);
    m.J_torque_N2m2s = t.J_torque;
    m.peak_torque_Nm = arr(t.peak_axis_Nm);
    m.peak_torque_norm_Nm = t.peak_norm_Nm;
  }
  m.limit_torque_Nm = arr(context.limits.torque_Nm);
  m.limit_rate_rad_s = context.limits.rate_rad_s;
  m.limit_accel_rad_s2 = context.limits.accel_rad_s2;
  m.min_T = context.min_T;
  if (context.binding != solver::LimitKind::none) m.binding_limit = solver::to_string(context.binding);

  if (sample_period_s > 0.0) {
    // Counted first, so an over-long request fails before anything is evaluated. The end point T is always
    // included: consumers that only interpolate must see the final state.
    const double T = profile.T_s();
    const auto n_regular = static_cast<std::size_t>(std::floor(T / sample_period_s * (1.0 + 1e-12))) + 1;
    const bool end_on_grid = std::abs(static_cast<double>(n_regular - 1) * sample_period_s - T) <= 1e-9 * T;
    const std::size_t n = n_regular + (end_on_grid ? 0 : 1);
    if (n > kMaxProfileSamples) {
      return Error(ErrorCode::bound_exceeded, "sample period " + std::to_string(sample_period_s) + " s over " +
                                                  std::to_string(T) + " s gives " + std::to_string(n) +
                                                  " samples, bound is " + std::to_string(kMaxProfileSamples));
    }
    m.samples.reserve(n);
    for (std::size_t k = 0; k < n_regular; ++k) {
      m.samples.push_back(sample_at(profile, std::min(T, static_cast<double>(k) * sample_period_s)));
    }
    if (!end_on_grid) m.samples.push_back(sample_at(profile, T));
  }
  if (Status s = validate(m); !s) return s.error();
  return m;
}

namespace {

solver::Result<solver::Profile> torque_profile(solver::Method method, const ReferenceProfile& msg) {
  if (msg.law_parameter_count != kTorqueTrajectoryParameters) {
    return solver::Error(solver::ErrorCode::bad_request, "a torque law has %zu parameters, got %u",
                         kTorqueTrajectoryParameters, static_cast<unsigned>(msg.law_parameter_count));
  }
  const std::optional<solver::Vehicle> vehicle = vehicle_from(msg.inertia_kg_m2);
  if (!vehicle) return solver::Error(solver::ErrorCode::bad_request, "a torque law needs the profile's inertia_kg_m2");
  const auto valid = solver::validate_vehicle(*vehicle);
  if (!valid) return valid.error();
  if (!(std::isfinite(msg.T_s) && msg.T_s > 0.0)) {
    return solver::Error(solver::ErrorCode::bad_duration, "T_s must be finite and > 0");
  }
  // As solve_optimal_torque_profile scales it (solver.cpp): I / (trace / 3).
  const double scale = solver::inertia_scale_kg_m2(valid.value());
  const solver::Mat3 I = valid->inertia_kg_m2 / scale;
  solver::TorqueLawParameters p;
  std::copy_n(msg.law_parameters.begin(), kTorqueTrajectoryParameters, p.values.begin());
  p.values[13] = I(0, 0);
  p.values[14] = I(1, 1);
  p.values[15] = I(2, 2);
  p.values[16] = I(0, 1);
  p.values[17] = I(0, 2);
  p.values[18] = I(1, 2);
  solver::TorqueLaw law;
  if (!solver::TorqueLaw::from_parameters(p, scale, law)) {
    return solver::Error(solver::ErrorCode::non_finite,
                         "the torque law's parameters are not finite or do not integrate");
  }
  return solver::Profile(method, msg.T_s, law);
}

}  // namespace

solver::Result<solver::Profile> to_solver_profile(const ReferenceProfile& msg) {
  const auto method = solver::method_from_string(msg.method);
  if (!method) {
    return solver::Error(solver::ErrorCode::unknown_method, "unknown method '%.*s'",
                         static_cast<int>(msg.method.size()), msg.method.data());
  }
  if (msg.law_kind != kLawConical && msg.law_kind != kLawExtremal && msg.law_kind != kLawTorque) {
    return solver::Error(solver::ErrorCode::bad_request, "unknown law_kind %u", static_cast<unsigned>(msg.law_kind));
  }
  if (msg.law_parameter_count > kMaxLawParameters) {
    return solver::Error(solver::ErrorCode::bad_request, "law_parameter_count %u > 16",
                         static_cast<unsigned>(msg.law_parameter_count));
  }
  if (msg.law_kind == kLawTorque) return torque_profile(*method, msg);
  solver::LawParameters law;
  law.kind = msg.law_kind == kLawConical ? solver::LawKind::conical : solver::LawKind::extremal;
  law.values = msg.law_parameters;
  law.count = msg.law_parameter_count;
  auto profile = solver::Profile::from_parameters(*method, msg.T_s, law);
  if (!profile) return profile.error();
  return profile;
}

}  // namespace poinsot::transport
