// `poinsot compare --inertia I1,I2,I3`: the torque energy ∫|M|² dt of the kinematic optimum flown by a rigid body
// against the dynamic optimum (optimal_torque) for the same body, over the same sweep as the accuracy study.
#include "compare_torque.hpp"
#include "study_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <string>
#include <utility>

namespace poinsot::tools {
namespace {

using solver::Method;

struct Outcome {
  bool ok = false;
  double J_torque = 0.0;
  double time_us = 0.0;
  std::string code;
};

Outcome run(const solver::ManeuverSpec& spec, Method m) {
  const double t0 = thread_cpu_us();
  const auto r = solver::solve(spec, solver::SolveOptions{.method = m});
  const double t1 = thread_cpu_us();
  Outcome o;
  o.time_us = t1 - t0;
  o.ok = r.ok();
  if (r.ok()) {
    o.J_torque = solver::torque_cost(r.value(), *spec.vehicle);
  } else {
    o.code = std::string(solver::to_string(r.error().code()));
  }
  return o;
}

struct Row {
  double angle_deg = 0.0;
  Outcome kin, dyn;
  [[nodiscard]] bool both() const { return kin.ok && dyn.ok; }
  /// Fraction of the kinematic optimum's torque energy saved by the dynamic optimum.
  [[nodiscard]] double saving() const { return 1.0 - dyn.J_torque / kin.J_torque; }
};

}  // namespace

int run_compare_torque(std::ostream& out, std::vector<solver::ManeuverSpec> specs, const solver::Vec3& inertia_kg_m2,
                       const std::string& csv) {
  const solver::Vehicle vehicle{solver::Mat3(inertia_kg_m2.asDiagonal())};
  if (const auto v = solver::validate_vehicle(vehicle); !v.ok()) {
    out << "poinsot compare: --inertia: " << v.error().message() << "\n";
    return 2;
  }
  std::vector<Row> rows;
  rows.reserve(specs.size());
  for (solver::ManeuverSpec& s : specs) {
    s.vehicle = vehicle;
    Row r;
    r.angle_deg = solver::attitude_error_angle_rad(s.q0, s.qT) * 180.0 / std::numbers::pi;
    r.kin = run(s, Method::optimal);
    r.dyn = run(s, Method::optimal_torque);
    rows.push_back(r);
  }
  if (!csv.empty()) {
    std::FILE* f = std::fopen(csv.c_str(), "w");
    if (!f) {
      out << "poinsot compare: cannot write " << csv << "\n";
      return 2;
    }
    std::fprintf(f,
                 "index,angle_deg,optimal_status,optimal_J_torque,optimal_time_us,optimal_torque_status,"
                 "optimal_torque_J_torque,optimal_torque_time_us,saving\n");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::fprintf(f, "%zu,%.10g,%s,%.10g,%.1f,%s,%.10g,%.1f,%.10g\n", i, r.angle_deg,
                   r.kin.ok ? "ok" : r.kin.code.c_str(), r.kin.ok ? r.kin.J_torque : std::nan(""), r.kin.time_us,
                   r.dyn.ok ? "ok" : r.dyn.code.c_str(), r.dyn.ok ? r.dyn.J_torque : std::nan(""), r.dyn.time_us,
                   r.both() ? r.saving() : std::nan(""));
    }
    std::fclose(f);
  }

  int kin_ok = 0, dyn_ok = 0, worse = 0;
  std::vector<double> savings, t_kin, t_dyn;
  std::vector<std::pair<std::string, int>> codes;
  for (const Row& r : rows) {
    kin_ok += r.kin.ok;
    dyn_ok += r.dyn.ok;
    if (r.kin.ok) t_kin.push_back(r.kin.time_us);
    if (r.dyn.ok) t_dyn.push_back(r.dyn.time_us);
    if (!r.dyn.ok) {
      auto it = std::find_if(codes.begin(), codes.end(), [&](const auto& c) { return c.first == r.dyn.code; });
      if (it == codes.end()) {
        codes.emplace_back(r.dyn.code, 1);
      } else {
        ++it->second;
      }
    }
    if (r.both()) {
      savings.push_back(r.saving());
      worse += r.saving() < -1e-9;
    }
  }
  const auto n = static_cast<double>(rows.size());
  std::string failures;
  for (const auto& [c, k] : codes) failures += (failures.empty() ? "" : ", ") + c + " " + std::to_string(k);
  char inertia[96];
  std::snprintf(inertia, sizeof inertia, "%g, %g, %g", inertia_kg_m2.x(), inertia_kg_m2.y(), inertia_kg_m2.z());
  out << "### Torque energy: kinematic optimum vs optimal_torque, inertia (" << inertia << ") kg·m²\n\n";
  out << "- Manoeuvres: " << rows.size() << "; solved (verified): optimal " << kin_ok << " (" << pct(kin_ok / n)
      << "), optimal_torque " << dyn_ok << " (" << pct(dyn_ok / n) << ")\n";
  out << "- optimal_torque failures: " << (failures.empty() ? "none" : failures) << "\n";
  out << "- Saving 1 − J_torque(optimal_torque)/J_torque(optimal) over the " << savings.size() << " both solve: median "
      << pct(quantile(savings, 0.5)) << ", p95 " << pct(quantile(savings, 0.95)) << ", max "
      << pct(savings.empty() ? std::nan("") : *std::max_element(savings.begin(), savings.end()))
      << "; cases where optimal_torque costs more (must be 0): " << worse << "\n";
  char times[160];
  std::snprintf(times, sizeof times, "median %.1f µs (optimal) and %.1f µs (optimal_torque)", quantile(t_kin, 0.5),
                quantile(t_dyn, 0.5));
  out << "- Solve time per call (thread CPU, solved cases): " << times << "\n\n";
  out << "| rotation angle | manoeuvres | optimal_torque solved | saving median | saving p95 | saving max |\n"
      << "|---|---|---|---|---|---|\n";
  const std::pair<double, double> bins[] = {{0, 30}, {30, 60}, {60, 90}, {90, 120}, {120, 150}, {150, 180.0001}};
  for (const auto& [lo, hi] : bins) {
    int count = 0, solved = 0;
    std::vector<double> s;
    for (const Row& r : rows) {
      if (r.angle_deg < lo || r.angle_deg >= hi) continue;
      ++count;
      solved += r.dyn.ok;
      if (r.both()) s.push_back(r.saving());
    }
    if (count == 0) continue;
    char label[32];
    std::snprintf(label, sizeof label, "%.0f–%.0f°", lo, std::floor(hi));
    out << "| " << label << " | " << count << " | " << pct(solved / static_cast<double>(count)) << " | "
        << pct(quantile(s, 0.5)) << " | " << pct(quantile(s, 0.95)) << " | "
        << pct(s.empty() ? std::nan("") : *std::max_element(s.begin(), s.end())) << " |\n";
  }
  out << "\n";
  return 0;
}

}  // namespace poinsot::tools
