// `poinsot plot`: ω_i(t), λ_i(t), ε_i(t) of one manoeuvre, optimal and quasi_optimal side by side (the paper's
// Fig. 1–2). Drawn by gnuplot (Debian's gnuplot-nox): the data go inline as datablocks, so no temporary files.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "json_io.hpp"

namespace poinsot::tools {
namespace {

using solver::ManeuverSpec;
using solver::Method;

constexpr const char* kPlotHelp =
    R"(The manoeuvre is the first request line of --input (the `poinsot solve` format; "method" is ignored), or
by default the paper's case (6.6)–(6.7) with ΛT = Λ0 ∘ exp{e·27.5°/2}, e the axis (9.1), T = 1.
Both methods go through solver::solve (verified); a method that fails leaves its column with the error code.
With "inertia_kg_m2" in the request the right column is optimal_torque instead of quasi_optimal, and a fourth
row shows the feedforward torque M = I*eps + w x I*w [N m] of both profiles.
Output type from the extension: .png (pngcairo) or .svg. Needs gnuplot on PATH.
Exit status: 0 when the picture was written, 1 when neither method solved the manoeuvre, 2 on a command-line,
I/O or gnuplot error.)";

struct PlotArgs {
  std::string input;
  std::string output = "maneuver.png";
  int samples = 201;
  int width = 1500;
  int height = 1100;
};

ManeuverSpec paper_case() {
  const solver::Quat q0 = solver::Quat{0.7951, 0.2981, -0.3975, 0.3478}.normalized();
  const solver::Vec3 axis = solver::Vec3{0.04500, -0.07519, -0.99615}.normalized();
  ManeuverSpec s;
  s.q0 = q0;
  s.w0_rad_s = {0.2739, -0.2388, -0.3};
  s.qT = q0 * solver::exp_unit(axis, 27.5 * 3.14159265358979323846 / 180.0);
  s.wT_rad_s = {0.0, 0.0, -0.59};
  s.T_s = 1.0;
  return s;
}

struct Column {
  std::string title;
  std::string data;  // "t w1 w2 w3 l0 l1 l2 l3 e1 e2 e3" rows, then "M1 M2 M3" with a vehicle
  bool ok = false;
};

Column sample(const ManeuverSpec& spec, Method m, int n) {
  solver::SolveOptions o;
  o.method = m;
  const auto r = solver::solve(spec, o);
  Column c;
  char head[160];
  if (!r.ok()) {
    std::snprintf(head, sizeof head, "%s: %s", solver::to_string(m).data(),
                  std::string(solver::to_string(r.error().code())).c_str());
    c.title = head;
    return c;
  }
  c.ok = true;
  if (spec.vehicle) {
    std::snprintf(head, sizeof head, "%s, J·T³ = %.5f, ∫|M|² dt = %.6g N²m²s", solver::to_string(m).data(), r->J_nd(),
                  solver::torque_cost(r.value(), *spec.vehicle));
  } else {
    std::snprintf(head, sizeof head, "%s, J·T³ = %.5f", solver::to_string(m).data(), r->J_nd());
  }
  c.title = head;
  std::ostringstream d;
  d.precision(10);
  for (int i = 0; i < n; ++i) {
    const double t = spec.T_s * i / (n - 1);
    const solver::KinematicState s = r->at(t);
    d << t << ' ' << s.w.x() << ' ' << s.w.y() << ' ' << s.w.z() << ' ' << s.q.w() << ' ' << s.q.x() << ' ' << s.q.y()
      << ' ' << s.q.z() << ' ' << s.eps.x() << ' ' << s.eps.y() << ' ' << s.eps.z();
    if (spec.vehicle) {
      const solver::Vec3 M = solver::feedforward_torque(spec.vehicle->inertia_kg_m2, s.w, s.eps);
      d << ' ' << M.x() << ' ' << M.y() << ' ' << M.z();
    }
    d << '\n';
  }
  c.data = d.str();
  return c;
}

std::string ends_with_lower(const std::string& s, std::size_t n) {
  std::string e = s.size() >= n ? s.substr(s.size() - n) : s;
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

// Enhanced-text markup would turn "quasi_optimal" into a subscript.
std::string escaped(const std::string& s) {
  std::string r;
  for (char ch : s) {
    if (ch == '_') r += "\\\\";
    r += ch;
  }
  return r;
}

std::string script(const PlotArgs& a, const ManeuverSpec& spec, const Column (&cols)[2]) {
  std::ostringstream g;
  const bool svg = ends_with_lower(a.output, 4) == ".svg";
  g << "set terminal " << (svg ? "svg dynamic enhanced" : "pngcairo enhanced") << " size " << a.width << ',' << a.height
    << " font 'DejaVu Sans,11'\n";
  g << "set output '" << a.output << "'\n";
  for (int i = 0; i < 2; ++i) g << "$d" << i << " << EOD\n" << cols[i].data << "EOD\n";
  const char* right = spec.vehicle ? "optimal\\_torque" : "quasi-optimal";
  g << "set multiplot layout " << (spec.vehicle ? 4 : 3) << ",2 columnsfirst title 'Manoeuvre of T = " << spec.T_s
    << " s: optimal (left) and " << right << " (right)'\n";
  g << "set grid\nset key outside right\nset offsets graph 0, 0, 0.05, 0.05\nset xrange [0:" << spec.T_s << "]\n";
  const char* units_w = spec.T_s == 1.0 ? "" : " [rad/s]";
  const char* units_e = spec.T_s == 1.0 ? "" : " [rad/s^2]";
  for (int i = 0; i < 2; ++i) {
    const Column& c = cols[i];
    const std::string d = "$d" + std::to_string(i);
    auto panel = [&](const std::string& title, const std::string& ylabel, const std::string& plots) {
      g << "set title \"" << escaped(title) << "\"\nset ylabel \"" << ylabel << "\"\nset xlabel 't"
        << (spec.T_s == 1.0 ? "" : " [s]") << "'\n";
      if (c.ok) {
        g << "plot " << plots << "\n";
      } else {
        g << "unset key\nset label 1 'no profile' at graph 0.4,0.5\nplot [0:1] [0:1] NaN notitle\nunset label 1\n"
          << "set key outside right\n";
      }
    };
    // "$d u 1:<col> w l lw 2 t '{/Symbol <sym>}_<k>'" for n consecutive columns, comma-separated.
    const auto series = [&d](int first_col, int n, const char* sym, int first_k) {
      std::string s;
      for (int j = 0; j < n; ++j) {
        if (j > 0) s += ", ";
        s += d;
        s += " u 1:";
        s += std::to_string(first_col + j);
        s += " w l lw 2 t '{/Symbol ";
        s += sym;
        s += "}_";
        s += std::to_string(first_k + j);
        s += "'";
      }
      return s;
    };
    panel(c.title + ": angular velocity", std::string("{/Symbol w}_i") + units_w, series(2, 3, "w", 1));
    panel("attitude quaternion", "{/Symbol l}_i", series(5, 4, "l", 0));
    panel("angular acceleration", std::string("{/Symbol e}_i") + units_e, series(9, 3, "e", 1));
    if (spec.vehicle) {
      std::string torque;
      for (int j = 0; j < 3; ++j) {
        torque += (j > 0 ? ", " : "") + d + " u 1:" + std::to_string(12 + j) + " w l lw 2 t 'M_" +
                  std::to_string(j + 1) + "'";
      }
      panel("feedforward torque I{/Symbol e} + {/Symbol w} x I{/Symbol w}", "M_i [N m]", torque);
    }
  }
  g << "unset multiplot\n";
  return g.str();
}

int run_plot(const PlotArgs& a) {
  ManeuverSpec spec = paper_case();
  if (!a.input.empty()) {
    std::ifstream f(a.input);
    if (!f) {
      std::cerr << "poinsot plot: cannot open " << a.input << "\n";
      return 2;
    }
    std::string line;
    while (std::getline(f, line) && line.find_first_not_of(" \t\r") == std::string::npos) {
    }
    const auto r = parse_request(line);
    if (!r.ok()) {
      std::cerr << "poinsot plot: " << r.error().message() << "\n";
      return 2;
    }
    spec = r->spec;
  }
  // With an inertia the right column is the dynamic optimum, and both show the feedforward torque.
  const Method right = spec.vehicle ? Method::optimal_torque : Method::quasi_optimal;
  const Column cols[2] = {sample(spec, Method::optimal, a.samples), sample(spec, right, a.samples)};
  const std::string g = script(a, spec, cols);
  FILE* pipe = popen("gnuplot", "w");
  if (!pipe) {
    std::cerr << "poinsot plot: cannot start gnuplot\n";
    return 2;
  }
  std::fwrite(g.data(), 1, g.size(), pipe);
  if (pclose(pipe) != 0) {
    std::cerr << "poinsot plot: gnuplot failed\n";
    return 2;
  }
  std::cout << a.output << ": " << cols[0].title << "; " << cols[1].title << "\n";
  return cols[0].ok || cols[1].ok ? 0 : 1;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "Plot ω, λ, ε against time, optimal and quasi_optimal side by side");
  cmd->footer(kPlotHelp);
  cmd->add_option("-i,--input", a->input, "JSON Lines file; its first request is plotted (default: the paper's case)");
  cmd->add_option("-o,--output", a->output, "Output picture, .png or .svg")->capture_default_str();
  cmd->add_option("--samples", a->samples, "Samples per curve")->capture_default_str()->check(CLI::Range(2, 100000));
  cmd->add_option("--width", a->width, "Picture width [px]")->capture_default_str()->check(CLI::Range(200, 10000));
  cmd->add_option("--height", a->height, "Picture height [px]")->capture_default_str()->check(CLI::Range(200, 10000));
  cmd->final_callback([a]() { throw CLI::RuntimeError(run_plot(*a)); });
}

}  // namespace poinsot::tools
