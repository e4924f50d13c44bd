// The monitor's files per manoeuvre: the time history as CSV and a picture of q, ω, ε and the error (SVG).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "monitor.hpp"
#include "svg_plot.hpp"

namespace poinsot::monitor {

namespace {
constexpr double kArcsecPerRad = 206264.80624709636;

std::string file_stem(const std::string& request_id) {
  std::string s = request_id;
  for (char& c : s) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!keep) c = '_';
  }
  return s.empty() ? "unnamed" : s;
}
}  // namespace

void Monitor::write_outputs(const Manoeuvre& m, const Verdict& v, nlohmann::json& verdict) const {
  if (config_.output_dir.empty() || m.rows.empty()) return;
  const double epoch_s = m.profile_msg->epoch_s;
  const std::filesystem::path base = std::filesystem::path(config_.output_dir) / file_stem(m.request_id);
  const std::string csv = base.string() + ".csv";
  {
    std::ofstream out(csv);
    if (!out) {
      spdlog::warn("cannot write {}", csv);
      return;
    }
    out << "t_s,q0,q1,q2,q3,w_x_rad_s,w_y_rad_s,w_z_rad_s,eps_cmd_x_rad_s2,eps_cmd_y_rad_s2,eps_cmd_z_rad_s2,"
           "q_ref0,q_ref1,q_ref2,q_ref3,w_ref_x_rad_s,w_ref_y_rad_s,w_ref_z_rad_s,eps_ref_x_rad_s2,eps_ref_y_rad_s2,"
           "eps_ref_z_rad_s2,error_arcsec,sim_error_arcsec,ref_mismatch_rad,torque_cmd_x_Nm,torque_cmd_y_Nm,"
           "torque_cmd_z_Nm\n";
    char line[1024];
    for (const Row& r : m.rows) {
      const auto& t = r.tm;
      std::snprintf(line, sizeof line,
                    "%.9g,%.17g,%.17g,%.17g,%.17g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.17g,%.17g,%.17g,%.17g,%.12g,"
                    "%.12g,%.12g,%.12g,%.12g,%.12g,%.9g,%.9g,%.3g,%.12g,%.12g,%.12g\n",
                    r.t_s - epoch_s, t.q[0], t.q[1], t.q[2], t.q[3], t.w_rad_s[0], t.w_rad_s[1], t.w_rad_s[2],
                    t.eps_cmd_rad_s2[0], t.eps_cmd_rad_s2[1], t.eps_cmd_rad_s2[2], r.ref.q.w(), r.ref.q.x(),
                    r.ref.q.y(), r.ref.q.z(), r.ref.w.x(), r.ref.w.y(), r.ref.w.z(), r.ref.eps.x(), r.ref.eps.y(),
                    r.ref.eps.z(), r.error_rad * kArcsecPerRad, t.attitude_error_rad * kArcsecPerRad,
                    r.ref_mismatch_rad, t.torque_cmd_Nm[0], t.torque_cmd_Nm[1], t.torque_cmd_Nm[2]);
      out << line;
    }
  }
  verdict["csv"] = csv;
  if (config_.plot != "svg") return;

  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  std::vector<Panel> panels(4);
  panels[0] = {"attitude quaternion q (flown)", "q", {}};
  panels[1] = {"body rate w (flown)", "rad/s", {}};
  panels[2] = {"commanded angular acceleration eps", "rad/s^2", {}};
  panels[3] = {"attitude error against the monitor's reference", "arcsec", {}};
  const char* qn[] = {"q0", "q1", "q2", "q3"};
  const char* xn[] = {"x", "y", "z"};
  for (int k = 0; k < 4; ++k) panels[0].series.push_back({qn[k], colors[k], {}, {}});
  for (int k = 0; k < 3; ++k) panels[1].series.push_back({std::string("w_") + xn[k], colors[k], {}, {}});
  for (int k = 0; k < 3; ++k) panels[2].series.push_back({std::string("eps_") + xn[k], colors[k], {}, {}});
  panels[3].series.push_back({"error", colors[0], {}, {}});
  for (const Row& r : m.rows) {
    const double t = r.t_s - epoch_s;
    for (std::size_t k = 0; k < 4; ++k) {
      panels[0].series[k].x.push_back(t);
      panels[0].series[k].y.push_back(r.tm.q[k]);
    }
    for (std::size_t k = 0; k < 3; ++k) {
      panels[1].series[k].x.push_back(t);
      panels[1].series[k].y.push_back(r.tm.w_rad_s[k]);
      panels[2].series[k].x.push_back(t);
      panels[2].series[k].y.push_back(r.tm.eps_cmd_rad_s2[k]);
    }
    panels[3].series[0].x.push_back(t);
    panels[3].series[0].y.push_back(r.error_rad * kArcsecPerRad);
  }
  // With a vehicle or a torque limit: the commanded torque against its limits (±limit per axis, a lighter colour).
  const solver::Vec3& torque_limit = v.limit.limits.torque_Nm;
  if (v.vehicle || torque_limit.maxCoeff() > 0.0) {
    Panel torque{"commanded torque M against its limits (+-limit per axis)", "N m", {}};
    const char* light[] = {"#9ecae1", "#f4a6a6", "#a1d99b"};
    const double t0 = m.rows.front().t_s - epoch_s, t1 = m.rows.back().t_s - epoch_s;
    for (std::size_t k = 0; k < 3; ++k) {
      Series flown{std::string("M_") + xn[k], colors[k], {}, {}};
      for (const Row& r : m.rows) {
        flown.x.push_back(r.t_s - epoch_s);
        flown.y.push_back(r.tm.torque_cmd_Nm[k]);
      }
      torque.series.push_back(std::move(flown));
      const double limit = torque_limit[static_cast<Eigen::Index>(k)];
      if (!(limit > 0.0)) continue;
      torque.series.push_back({std::string("+limit_") + xn[k], light[k], {t0, t1}, {limit, limit}});
      torque.series.push_back({std::string("-limit_") + xn[k], light[k], {t0, t1}, {-limit, -limit}});
    }
    panels.push_back(std::move(torque));
  }
  const std::string svg = base.string() + ".svg";
  // fmt's {:g}, not std::to_string: an error of 7e-9 arcsec must not print as 0.000000.
  const std::string title = fmt::format("{} ({}, T = {:g} s): terminal attitude error {:.3g} arcsec", m.request_id,
                                        m.profile_msg->method, m.profile_msg->T_s, v.terminal_attitude_error_arcsec);
  if (write_svg(svg, title, "t [s] since the profile's epoch", panels)) {
    verdict["plot"] = svg;
  } else {
    spdlog::warn("cannot write {}", svg);
  }
}

}  // namespace poinsot::monitor
