#include "poinsot/transport/profile_codec.hpp"

#include <cmath>
#include <string>

#include "poinsot/solver/method.hpp"
#include "poinsot/solver/quaternion.hpp"

namespace poinsot::transport {
namespace {

ProfileSample sample_at(const solver::Profile& p, double t_s) {
  const solver::KinematicState s = p.at(t_s);
  return {t_s, solver::to_wxyz(s.q), {s.w.x(), s.w.y(), s.w.z()}, {s.eps.x(), s.eps.y(), s.eps.z()}};
}

}  // namespace

Result<ReferenceProfile> make_reference_profile(const solver::VerifiedProfile& profile, std::string spacecraft_id,
                                                std::string request_id, double epoch_s, double sample_period_s) {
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
  const solver::LawParameters law = profile.parameters();
  m.law_kind = law.kind == solver::LawKind::conical ? kLawConical : kLawExtremal;
  m.law_parameters = law.values;
  m.law_parameter_count = static_cast<std::uint8_t>(law.count);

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

solver::Result<solver::Profile> to_solver_profile(const ReferenceProfile& msg) {
  const auto method = solver::method_from_string(msg.method);
  if (!method) {
    return solver::Error(solver::ErrorCode::unknown_method, "unknown method '%.*s'",
                         static_cast<int>(msg.method.size()), msg.method.data());
  }
  if (msg.law_kind != kLawConical && msg.law_kind != kLawExtremal) {
    return solver::Error(solver::ErrorCode::bad_request, "unknown law_kind %u", static_cast<unsigned>(msg.law_kind));
  }
  if (msg.law_parameter_count > kMaxLawParameters) {
    return solver::Error(solver::ErrorCode::bad_request, "law_parameter_count %u > 16",
                         static_cast<unsigned>(msg.law_parameter_count));
  }
  solver::LawParameters law;
  law.kind = msg.law_kind == kLawConical ? solver::LawKind::conical : solver::LawKind::extremal;
  law.values = msg.law_parameters;
  law.count = msg.law_parameter_count;
  auto profile = solver::Profile::from_parameters(*method, msg.T_s, law);
  if (!profile) return profile.error();
  return profile;
}

}  // namespace poinsot::transport
