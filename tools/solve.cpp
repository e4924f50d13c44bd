// `poinsot solve`: one manoeuvre per JSON line in, one JSON answer per line out, in order.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "json_io.hpp"

namespace poinsot::tools {
namespace {

constexpr const char* kSolveHelp =
    R"(Solve manoeuvres given as JSON Lines (one object per line) and print one JSON answer per line, in order.

Input line:
  {"q0":[w,x,y,z], "w0_rad_s":[x,y,z], "qT":[w,x,y,z], "wT_rad_s":[x,y,z], "T_s":60,
   "method":"auto", "sample_times_s":[0,30,60], "id":<any, echoed back>}
  Quaternions scalar-first, body relative to inertial; a norm within 1e-3 of 1 is normalised (and said in
  "warnings"), beyond that rejected non_unit_quaternion. Rates in body axes.
  method: auto (default) | eigenaxis | regular_precession | quasi_optimal | optimal.
  auto: the exact case where it applies, else both quasi_optimal and optimal, returning the lower J; the
  answer lists what it tried in "candidates":[{"method","status","J_nd"|"code"}].
Answer line:
  {"status":"ok", "method":..., "J":<rad^2/s^3>, "J_nd":<J*T^3>, "parameters":{...}, "bc_residual":...,
   "peak_eps_rad_s2":..., "peak_w_rad_s":..., "eps_sq_bound_rad2_s4":..., "solve_time_us":...,
   "samples":[{"t_s","q","w_rad_s","eps_rad_s2"}...], "warnings":[...], "candidates":[...]}
  or {"status":"rejected"|"failed", "error":{"code":..., "message":...}}.
  rejected = bad input (bad JSON, missing/non-finite fields, non-unit quaternion, T_s <= 0, rates beyond
  10 rad/s or 15 rad per manoeuvre, unknown method, sample time outside [0, T_s]); failed = valid input the
  method cannot solve (no_root, not_applicable, verification_failed, ...). Blank lines are skipped.
Exit status: 0 when every answer is ok, 1 when any is not, 2 on a command-line or I/O error.)";

struct SolveArgs {
  std::string input;
};

int run_solve(const SolveArgs& args) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (!args.input.empty() && args.input != "-") {
    file.open(args.input);
    if (!file) {
      std::cerr << "poinsot solve: cannot open " << args.input << "\n";
      return 2;
    }
    in = &file;
  }
  bool all_ok = true;
  std::string line;
  while (std::getline(*in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json answer;
    const auto request = parse_request(line);
    if (!request.ok()) {
      answer = error_to_json(request.error());
    } else {
      solver::SolveOptions options;
      options.method = request->method;
      solver::SolveReport report;
      const auto t0 = std::chrono::steady_clock::now();
      const auto profile = solver::solve(request->spec, options, &report);
      const auto t1 = std::chrono::steady_clock::now();
      answer =
          profile.ok() ? profile_to_json(profile.value(), request->sample_times_s) : error_to_json(profile.error());
      add_report_to_json(answer, report, request->method);
      answer["solve_time_us"] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      if (request->id) answer["id"] = *request->id;
    }
    all_ok = all_ok && answer["status"] == "ok";
    std::cout << answer.dump() << '\n' << std::flush;
  }
  return all_ok ? 0 : 1;
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand("solve", "Solve manoeuvres from JSON Lines (stdin or --input)");
  cmd->footer(kSolveHelp);
  cmd->add_option("-i,--input", args->input, "Input file of JSON Lines ('-' or absent: stdin)");
  cmd->final_callback([args]() { throw CLI::RuntimeError(run_solve(*args)); });
}

}  // namespace poinsot::tools
