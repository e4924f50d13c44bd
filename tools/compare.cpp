// `poinsot compare`: the accuracy study of the paper's closed form against the true optimum.
//
// Each manoeuvre is solved three times through solver::solve (so every answer is independently verified): with
// quasi_optimal, with optimal and with auto. Reported: how often each converges, the gap (J_quasi − J_opt)/J_opt
// overall and by rotation angle and by boundary rate, whether auto returned the cheaper of the two, and the solve
// times.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "commands.hpp"
#include "compare_torque.hpp"
#include "json_io.hpp"
#include "study_stats.hpp"

namespace poinsot::tools {
namespace {

using solver::ManeuverSpec;
using solver::Method;
using solver::Quat;
using solver::Vec3;

constexpr const char* kCompareHelp =
    R"(Manoeuvres come from --input (JSON Lines, the `poinsot solve` request format; "method" and
"sample_times_s" are ignored) or from a generated sweep: q0 uniform, end attitude a rotation about a uniform
random body axis by an angle uniform in [--angle-min-deg, --angle-max-deg], ω0 and ωT of uniform random
direction and magnitude uniform in [0, --rate-max] rad per manoeuvre time, T = --T-s. Same --seed, same sweep.

The gap is (J_quasi − J_opt)/J_opt over the manoeuvres both methods solve. Rate bins use max(|ω0|, |ωT|)·T.
auto must return the lower of the two: "auto above the lower" counts where it did not (by more than 1e-9).
The study lifts the solver's bound on |ω|·T (15 rad, what poinsot solve and the planner admit) to 50 rad, so
that a sweep beyond it shows why the bound is there.
Times are thread CPU time per solver::solve call (validation, solve, independent verification): on a shared,
loaded machine wall time would mostly measure waiting for the CPU.
With --inertia I1,I2,I3 the study is instead the torque energy ∫|M|² dt of the kinematic optimum (optimal) flown
by that body against the dynamic optimum (optimal_torque): saving = 1 − J_torque(optimal_torque)/J_torque(optimal).
Exit status: 0 on success (whatever the methods answered), 2 on a command-line or I/O error.)";

struct CompareArgs {
  std::string input;
  std::string csv;
  std::uint64_t seed = 1;
  int count = 1000;
  double angle_min_deg = 0.0;
  double angle_max_deg = 180.0;
  double rate_max = 1.5;
  double T_s = 60.0;
  std::vector<double> inertia;  ///< --inertia I1,I2,I3: the torque-energy study instead (compare_torque.cpp)
};

struct Outcome {
  bool ok = false;
  double J_nd = 0.0;
  double time_us = 0.0;
  std::string code;
};

struct Row {
  double angle_deg = 0.0;
  double rate_nd = 0.0;
  Outcome quasi, opt, automatic;
  [[nodiscard]] bool both() const { return quasi.ok && opt.ok; }
  [[nodiscard]] double lower() const {
    return both() ? std::min(quasi.J_nd, opt.J_nd) : (opt.ok ? opt.J_nd : quasi.J_nd);
  }
  [[nodiscard]] double gap() const { return (quasi.J_nd - opt.J_nd) / opt.J_nd; }
};

Quat random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat{n(rng), n(rng), n(rng), n(rng)}.normalized();
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3{n(rng), n(rng), n(rng)}.normalized();
}

std::vector<ManeuverSpec> generate(const CompareArgs& a) {
  std::mt19937_64 rng(a.seed);
  std::uniform_real_distribution<double> angle(a.angle_min_deg, a.angle_max_deg), rate(0.0, a.rate_max);
  std::vector<ManeuverSpec> specs;
  specs.reserve(static_cast<std::size_t>(a.count));
  for (int i = 0; i < a.count; ++i) {
    ManeuverSpec s;
    s.q0 = random_unit(rng);
    const Vec3 axis = random_direction(rng);
    s.qT = s.q0 * solver::exp_unit(axis, angle(rng) * std::numbers::pi / 180.0);
    s.w0_rad_s = random_direction(rng) * rate(rng) / a.T_s;
    s.wT_rad_s = random_direction(rng) * rate(rng) / a.T_s;
    s.T_s = a.T_s;
    specs.push_back(s);
  }
  return specs;
}

bool read_input(const std::string& path, std::vector<ManeuverSpec>& specs, int& rejected) {
  std::ifstream file(path);
  if (!file) return false;
  std::string line;
  while (std::getline(file, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto r = parse_request(line);
    if (r.ok()) {
      specs.push_back(r->spec);
    } else {
      ++rejected;
    }
  }
  return true;
}

Outcome run(const ManeuverSpec& spec, Method m) {
  solver::SolveOptions o;
  o.method = m;
  o.limits.max_rate_times_T_rad = 50.0;
  const double t0 = thread_cpu_us();
  const auto r = solver::solve(spec, o);
  const double t1 = thread_cpu_us();
  Outcome out;
  out.time_us = t1 - t0;
  out.ok = r.ok();
  if (r.ok()) {
    out.J_nd = r->J_nd();
  } else {
    out.code = std::string(solver::to_string(r.error().code()));
  }
  return out;
}

struct Bin {
  std::string label;
  double lo, hi;
};

void print_gap_table(std::ostream& out, const std::vector<Row>& rows, const std::vector<Bin>& bins, bool by_angle,
                     const char* heading) {
  out << "| " << heading << " | manoeuvres | quasi solved | optimal solved | gap median | gap p95 | gap max |"
      << " within 1% |\n|---|---|---|---|---|---|---|---|\n";
  for (const Bin& b : bins) {
    int n = 0, q = 0, o = 0, within = 0;
    std::vector<double> gaps;
    for (const Row& r : rows) {
      const double x = by_angle ? r.angle_deg : r.rate_nd;
      if (x < b.lo || x >= b.hi) continue;
      ++n;
      q += r.quasi.ok;
      o += r.opt.ok;
      if (r.both()) {
        gaps.push_back(r.gap());
        within += r.gap() <= 0.01;
      }
    }
    if (n == 0) continue;
    out << "| " << b.label << " | " << n << " | " << pct(static_cast<double>(q) / n) << " | "
        << pct(static_cast<double>(o) / n) << " | " << pct(quantile(gaps, 0.5)) << " | " << pct(quantile(gaps, 0.95))
        << " | " << pct(gaps.empty() ? std::nan("") : *std::max_element(gaps.begin(), gaps.end())) << " | "
        << (gaps.empty() ? std::string("–") : pct(static_cast<double>(within) / static_cast<double>(gaps.size())))
        << " |\n";
  }
  out << "\n";
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream f(path);
  f << "index,angle_deg,rate_nd,quasi_status,quasi_J_nd,quasi_time_us,optimal_status,optimal_J_nd,optimal_time_us,"
       "gap,auto_status,auto_J_nd,auto_time_us\n";
  f.precision(10);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    f << i << ',' << r.angle_deg << ',' << r.rate_nd << ',' << (r.quasi.ok ? "ok" : r.quasi.code) << ','
      << (r.quasi.ok ? r.quasi.J_nd : std::nan("")) << ',' << r.quasi.time_us << ',' << (r.opt.ok ? "ok" : r.opt.code)
      << ',' << (r.opt.ok ? r.opt.J_nd : std::nan("")) << ',' << r.opt.time_us << ','
      << (r.both() ? r.gap() : std::nan("")) << ',' << (r.automatic.ok ? "ok" : r.automatic.code) << ','
      << (r.automatic.ok ? r.automatic.J_nd : std::nan("")) << ',' << r.automatic.time_us << '\n';
  }
}

void summarise(std::ostream& out, const std::vector<Row>& rows, int rejected) {
  const auto n = static_cast<double>(rows.size());
  int q = 0, o = 0, both = 0, below = 0, a = 0, auto_above = 0;
  std::vector<double> gaps, tq, to, ta;
  std::vector<std::pair<std::string, int>> quasi_codes, opt_codes;
  auto count_code = [](std::vector<std::pair<std::string, int>>& v, const std::string& c) {
    for (auto& [k, m] : v) {
      if (k == c) {
        ++m;
        return;
      }
    }
    v.emplace_back(c, 1);
  };
  for (const Row& r : rows) {
    q += r.quasi.ok;
    o += r.opt.ok;
    if (r.quasi.ok) tq.push_back(r.quasi.time_us);
    if (r.opt.ok) to.push_back(r.opt.time_us);
    a += r.automatic.ok;
    if (r.automatic.ok) {
      ta.push_back(r.automatic.time_us);
      auto_above += r.automatic.J_nd > r.lower() * (1.0 + 1e-9);
    }
    if (!r.quasi.ok) count_code(quasi_codes, r.quasi.code);
    if (!r.opt.ok) count_code(opt_codes, r.opt.code);
    if (r.both()) {
      ++both;
      gaps.push_back(r.gap());
      below += r.gap() < -1e-9;
    }
  }
  auto codes = [](const std::vector<std::pair<std::string, int>>& v) {
    std::string s;
    for (const auto& [k, m] : v) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(m);
    return s.empty() ? std::string("none") : s;
  };
  int within1 = 0;
  for (double g : gaps) within1 += g <= 0.01;
  out << "### Overall\n\n";
  out << "- Manoeuvres: " << rows.size() << (rejected ? " (" + std::to_string(rejected) + " input lines rejected)" : "")
      << "\n";
  out << "- Converged (verified): quasi_optimal " << q << " (" << pct(q / n) << "), optimal " << o << " (" << pct(o / n)
      << ")\n";
  out << "- Failures: quasi_optimal: " << codes(quasi_codes) << "; optimal: " << codes(opt_codes) << "\n";
  out << "- Gap (J_quasi − J_opt)/J_opt over the " << both << " manoeuvres both solve: median "
      << pct(quantile(gaps, 0.5)) << ", p95 " << pct(quantile(gaps, 0.95)) << ", max "
      << pct(gaps.empty() ? std::nan("") : *std::max_element(gaps.begin(), gaps.end()))
      << "; within 1%: " << pct(gaps.empty() ? std::nan("") : within1 / static_cast<double>(gaps.size())) << "\n";
  out << "- Cases where quasi_optimal is below optimal by more than 1e-9 (optimal on a non-global extremal): " << below
      << "\n";
  const double mq = quantile(tq, 0.5), mo = quantile(to, 0.5);
  out << "- Solve time per call (thread CPU, solved cases), median / p95: quasi_optimal " << num(mq, "%.1f") << " / "
      << num(quantile(tq, 0.95), "%.1f") << " µs, optimal " << num(mo, "%.1f") << " / "
      << num(quantile(to, 0.95), "%.1f") << " µs (p99 " << num(quantile(to, 0.99), "%.1f")
      << " µs); median ratio optimal/quasi " << num(mo / mq, "%.1f") << "×\n";
  out << "- auto: converged " << a << " (" << pct(a / n) << "); J above the lower of quasi_optimal and optimal in "
      << auto_above << "; time median / p95 / p99 " << num(quantile(ta, 0.5), "%.1f") << " / "
      << num(quantile(ta, 0.95), "%.1f") << " / " << num(quantile(ta, 0.99), "%.1f") << " µs\n\n";

  print_gap_table(out, rows,
                  {{"0–30°", 0, 30},
                   {"30–60°", 30, 60},
                   {"60–90°", 60, 90},
                   {"90–120°", 90, 120},
                   {"120–150°", 120, 150},
                   {"150–180°", 150, 180.0001}},
                  true, "rotation angle");
  print_gap_table(out, rows,
                  {{"0–0.25", 0, 0.25},
                   {"0.25–0.5", 0.25, 0.5},
                   {"0.5–1.0", 0.5, 1.0},
                   {"1.0–1.5", 1.0, 1.5},
                   {"1.5–3", 1.5, 3.0},
                   {"3–5", 3.0, 5.0},
                   {"5–10", 5.0, 10.0},
                   {"10–15", 10.0, 15.0},
                   {"≥ 15", 15.0, 1e300}},
                  false, "max(‖ω0‖, ‖ωT‖)·T [rad]");
}

int run_compare(const CompareArgs& a) {
  std::vector<ManeuverSpec> specs;
  int rejected = 0;
  if (!a.input.empty()) {
    if (!read_input(a.input, specs, rejected)) {
      std::cerr << "poinsot compare: cannot open " << a.input << "\n";
      return 2;
    }
  } else {
    specs = generate(a);
  }
  if (!a.inertia.empty()) {
    return run_compare_torque(std::cout, std::move(specs), {a.inertia[0], a.inertia[1], a.inertia[2]}, a.csv);
  }
  std::vector<Row> rows;
  rows.reserve(specs.size());
  for (const ManeuverSpec& s : specs) {
    Row r;
    r.angle_deg = solver::attitude_error_angle_rad(s.q0, s.qT) * 180.0 / std::numbers::pi;
    r.rate_nd = std::max(s.w0_rad_s.norm(), s.wT_rad_s.norm()) * s.T_s;
    r.quasi = run(s, Method::quasi_optimal);
    r.opt = run(s, Method::optimal);
    r.automatic = run(s, Method::auto_select);
    rows.push_back(r);
  }
  if (!a.csv.empty()) {
    write_csv(a.csv, rows);
    if (!std::ofstream(a.csv, std::ios::app)) {
      std::cerr << "poinsot compare: cannot write " << a.csv << "\n";
      return 2;
    }
  }
  summarise(std::cout, rows, rejected);
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Accuracy study: quasi_optimal against optimal on many manoeuvres");
  cmd->footer(kCompareHelp);
  cmd->add_option("-i,--input", a->input, "JSON Lines file of manoeuvres (default: a generated sweep)");
  cmd->add_option("--csv", a->csv, "Write one row per manoeuvre to this CSV file");
  cmd->add_option("--seed", a->seed, "Seed of the generated sweep")->capture_default_str();
  cmd->add_option("--count", a->count, "Manoeuvres in the generated sweep")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--angle-min-deg", a->angle_min_deg, "Smallest rotation angle [deg]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--angle-max-deg", a->angle_max_deg, "Largest rotation angle [deg]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--rate-max", a->rate_max, "Largest |ω0|, |ωT| in rad per manoeuvre time")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50.0));  // beyond the solver's admitted 15: to show why it stops there
  cmd->add_option("--T-s", a->T_s, "Manoeuvre duration of the sweep [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--inertia", a->inertia,
                  "Principal moments I1,I2,I3 [kg m^2]: compare the torque energy of optimal with optimal_torque")
      ->delimiter(',')
      ->expected(3);
  cmd->final_callback([a]() { throw CLI::RuntimeError(run_compare(*a)); });
}

}  // namespace poinsot::tools
