#include "poinsot/component/profile_bridge.hpp"

#include <algorithm>

namespace poinsot::component {

transport::ReferenceProfile make_reference_profile(const solver::Profile& profile, const std::string& spacecraft_id,
                                                   const std::string& request_id, double epoch_s,
                                                   std::size_t sample_count) {
  transport::ReferenceProfile m;
  m.spacecraft_id = spacecraft_id;
  m.request_id = request_id;
  m.method = std::string(solver::to_string(profile.method()));
  m.epoch_s = epoch_s;
  m.T_s = profile.T_s();
  m.J_rad2_s3 = profile.J();
  m.J_nd = profile.J_nd();
  m.peak_eps_rad_s2 = profile.peak_eps_rad_s2();
  m.peak_w_rad_s = profile.peak_w_rad_s();
  m.bc_residual = profile.bc_residual();
  const solver::LawParameters p = profile.parameters();
  m.law_kind = static_cast<std::uint8_t>(p.kind);
  m.law_parameter_count = static_cast<std::uint8_t>(std::min(p.count, transport::kMaxLawParameters));
  std::copy_n(p.values.begin(), m.law_parameter_count, m.law_parameters.begin());
  sample_count = std::min(sample_count, transport::kMaxProfileSamples);
  m.samples.reserve(sample_count);
  for (std::size_t i = 0; i < sample_count; ++i) {
    const double t_s =
        sample_count == 1 ? 0.0 : profile.T_s() * static_cast<double>(i) / static_cast<double>(sample_count - 1);
    const solver::KinematicState s = profile.at(t_s);
    transport::ProfileSample ps;
    ps.t_s = t_s;
    ps.q = solver::to_wxyz(s.q);
    ps.w_rad_s = {s.w.x(), s.w.y(), s.w.z()};
    ps.eps_rad_s2 = {s.eps.x(), s.eps.y(), s.eps.z()};
    m.samples.push_back(ps);
  }
  return m;
}

solver::Result<solver::Profile> to_solver_profile(const transport::ReferenceProfile& msg) {
  const auto method = solver::method_from_string(msg.method);
  if (!method || *method == solver::Method::auto_select) {
    return solver::Error(solver::ErrorCode::unknown_method, "profile carries method '%.40s'", msg.method.c_str());
  }
  if (msg.law_kind > static_cast<std::uint8_t>(solver::LawKind::extremal)) {
    return solver::Error(solver::ErrorCode::bad_request, "unknown law kind %u", unsigned{msg.law_kind});
  }
  solver::LawParameters p;
  p.kind = static_cast<solver::LawKind>(msg.law_kind);
  p.count = std::min<std::size_t>(msg.law_parameter_count, solver::LawParameters::kMax);
  std::copy_n(msg.law_parameters.begin(), p.count, p.values.begin());
  auto profile = solver::Profile::from_parameters(*method, msg.T_s, p);
  if (!profile) return profile.error();
  solver::Profile out = profile.value();
  out.set_bc_residual(msg.bc_residual);
  return out;
}

}  // namespace poinsot::component
