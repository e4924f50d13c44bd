// `poinsot request`: publishes manoeuvre requests to a running planner over DDS, waits for each status (and
// profile), prints one JSON answer per request, in input order.
//
// Delivery (probe, re-send with the same id, one answer per id) is poinsot::client's (client/requester.hpp); this
// file is the command line and the JSON in and out.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "json_io.hpp"
#include "poinsot/client/requester.hpp"
#include "poinsot/transport/profile_codec.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::tools {
namespace {

namespace tp = poinsot::transport;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr const char* kRequestHelp =
    R"(Publish manoeuvre requests to a running poinsot-planner and print one JSON answer per request.

Input: the JSON Lines of `poinsot solve` (from --json, --input FILE or stdin), plus optional per-line fields
  "spacecraft_id", "request_id" (default: the "id" if it is a string, else <requester>-<pid>-<n>),
  "epoch_s", "sample_period_s".
Answer line:
  {"id":..., "request_id":..., "status":"ok"|"rejected"|"failed"|"timeout", "error":{"code","message"},
   "solve_time_us":..., "latency_ms":<first send to status>, "sends":<1 + re-sends>, "statuses_received":<n>,
   "profile":{"method","J","J_nd","peak_eps_rad_s2","peak_w_rad_s","bc_residual","epoch_s","T_s"} | "superseded" | null}
  With a vehicle the profile also has "J_torque", "peak_torque_Nm", "peak_torque_norm_Nm"; with "T_s":"min" its
  T_s is the one found and "binding_limit" names the limit that binds there.
  Lines that do not parse are answered locally ("status":"rejected", "local":true) and never sent.
Delivery: the first request is a probe, re-sent every 20, 40, 80 ms ... (up to --resend-period) until the
  planner answers it, and only then are the others sent (a fresh writer's first samples can be lost while the
  planner's reader is still discovering it). Then a request without a status is re-sent with the same request_id
  when no status at all arrived for --resend-period seconds, or after ten periods regardless; the planner
  answers each id once. --repeat N sends every input request N times under distinct ids (<id>-<k>).
Exit status: 0 when every answer is ok, 1 when any is rejected or failed, 3 when any timed out, 2 on a
  command-line, I/O or transport error. A summary JSON line goes to stderr (or --summary FILE).)";

struct RequestArgs {
  std::string input;
  std::vector<std::string> json_lines;
  std::string spacecraft = "sc-1";
  std::string requester;
  int domain_id = 0;
  std::string transport;
  std::string dds_config;
  double timeout_s = 30.0;
  double resend_period_s = 1.0;
  double wait_planner_s = 10.0;
  int repeat = 1;
  bool wait_profile = true;
  double epoch_s = 0.0;
  double sample_period_s = 0.0;
  std::string summary_file;
  std::string security_dir;  ///< DDS Security credentials (docs/security.md); empty = off
  std::string security_identity = "request";
  std::string security_log;
};

// One input line: a request to send, or a line answered locally. Its implicit members may throw (json, strings):
// it lives in the command's set-up and output code, where an exception ends the command with its message.
struct Pending {  // NOLINT(bugprone-exception-escape)
  std::optional<json> id;
  std::optional<tp::ManeuverRequest> request;  ///< empty when the line was rejected locally
  json local_answer;
  client::Requester::Handle handle = 0;  ///< when `request` is set
};

bool read_inputs(const RequestArgs& a, std::vector<std::string>& lines) {
  if (!a.json_lines.empty()) {
    lines = a.json_lines;
    return true;
  }
  std::ifstream file;
  std::istream* in = &std::cin;
  if (!a.input.empty() && a.input != "-") {
    file.open(a.input);
    if (!file) return false;
    in = &file;
  }
  std::string line;
  while (std::getline(*in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  return true;
}

template <class T>
T field_or(const json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  return (it != j.end() && !it->is_null()) ? it->get<T>() : fallback;
}

std::vector<Pending> build_requests(const RequestArgs& a, const std::vector<std::string>& lines) {
  std::vector<Pending> out;
  const std::string requester = a.requester.empty() ? "poinsot-request-" + std::to_string(getpid()) : a.requester;
  std::size_t n = 0;
  for (const std::string& line : lines) {
    const auto parsed = parse_request(line);
    for (int k = 0; k < a.repeat; ++k, ++n) {
      Pending p;
      if (!parsed.ok()) {
        p.local_answer = error_to_json(parsed.error());
        p.local_answer["local"] = true;
        out.push_back(std::move(p));
        continue;
      }
      const json j = json::parse(line, nullptr, false);
      p.id = parsed->id;
      tp::ManeuverRequest r;
      r.requester = requester;
      r.spacecraft_id = j.is_object() ? field_or<std::string>(j, "spacecraft_id", a.spacecraft) : a.spacecraft;
      std::string rid = j.is_object() ? field_or<std::string>(j, "request_id", "") : "";
      if (rid.empty() && parsed->id && parsed->id->is_string()) rid = parsed->id->get<std::string>();
      if (rid.empty()) rid = requester + "-" + std::to_string(n);
      if (a.repeat > 1) rid += "-" + std::to_string(k);
      r.request_id = rid;
      r.q0 = solver::to_wxyz(parsed->spec.q0);
      r.qT = solver::to_wxyz(parsed->spec.qT);
      r.w0_rad_s = {parsed->spec.w0_rad_s.x(), parsed->spec.w0_rad_s.y(), parsed->spec.w0_rad_s.z()};
      r.wT_rad_s = {parsed->spec.wT_rad_s.x(), parsed->spec.wT_rad_s.y(), parsed->spec.wT_rad_s.z()};
      r.T_s = parsed->spec.T_s;
      r.method = std::string(solver::to_string(parsed->method));
      r.epoch_s = j.is_object() ? field_or<double>(j, "epoch_s", a.epoch_s) : a.epoch_s;
      r.sample_period_s = j.is_object() ? field_or<double>(j, "sample_period_s", a.sample_period_s) : a.sample_period_s;
      // Vehicle, limits and minimum T: the JSON's, in the message's fixed fields (zero = none).
      if (parsed->spec.vehicle) r.inertia_kg_m2 = tp::to_matrix3(parsed->spec.vehicle->inertia_kg_m2);
      const solver::ActuatorLimits& limits = parsed->spec.actuator_limits;
      r.limit_torque_Nm = {limits.torque_Nm.x(), limits.torque_Nm.y(), limits.torque_Nm.z()};
      r.limit_rate_rad_s = limits.rate_rad_s;
      r.limit_accel_rad_s2 = limits.accel_rad_s2;
      r.min_T = parsed->min_T;
      if (parsed->min_T) {
        r.T_max_s = parsed->T_max_s;
        r.T_s = 0.0;  // chosen by the planner
      }
      p.request = std::move(r);
      out.push_back(std::move(p));
    }
  }
  return out;
}

json profile_json(const tp::ReferenceProfile& p) {
  json out = {{"method", p.method},
              {"J", p.J_rad2_s3},
              {"J_nd", p.J_nd},
              {"peak_eps_rad_s2", p.peak_eps_rad_s2},
              {"peak_w_rad_s", p.peak_w_rad_s},
              {"bc_residual", p.bc_residual},
              {"epoch_s", p.epoch_s},
              {"T_s", p.T_s}};
  if (tp::vehicle_from(p.inertia_kg_m2)) {
    out["J_torque"] = p.J_torque_N2m2s;
    out["peak_torque_Nm"] = p.peak_torque_Nm;
    out["peak_torque_norm_Nm"] = p.peak_torque_norm_Nm;
  }
  if (p.min_T) out["binding_limit"] = p.binding_limit;
  return out;
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// One answer line; counts it into `summary`'s tallies. Under the requester's lock.
json answer_line(const Pending& p, const client::Requester::View& v, bool wait_profile, json& tally, int& exit_code,
                 std::vector<double>& latencies_ms) {
  json out;
  if (p.id) out["id"] = *p.id;
  if (!p.request) {
    out.update(p.local_answer);
    tally["local_rejected"] = tally["local_rejected"].get<int>() + 1;
    exit_code = std::max(exit_code, 1);
    return out;
  }
  const client::Tracked& t = v.requests[p.handle];
  out["request_id"] = p.request->request_id;
  out["spacecraft_id"] = p.request->spacecraft_id;
  out["sends"] = t.sends;
  if (!t.status) {
    out["status"] = "timeout";
    out["statuses_received"] = 0;
    tally["timeout"] = tally["timeout"].get<int>() + 1;
    exit_code = 3;
    return out;
  }
  const tp::ManeuverStatus& s = *t.status;
  out["status"] = std::string(tp::to_string(s.code));
  if (s.code != tp::StatusCode::ok) out["error"] = {{"code", s.error_code}, {"message", s.error_message}};
  out["solve_time_us"] = s.solve_time_us;
  const double latency_ms = std::chrono::duration<double, std::milli>(t.status_at - t.first_sent).count();
  out["latency_ms"] = latency_ms;
  latencies_ms.push_back(latency_ms);
  out["statuses_received"] = t.statuses;
  tally["duplicate_statuses"] = tally["duplicate_statuses"].get<int>() + (t.statuses - 1);
  if (t.profile) {
    out["profile"] = profile_json(*t.profile);
  } else {
    const bool complete = !wait_profile || v.superseded(p.handle);
    out["profile"] = (s.code == tp::StatusCode::ok && complete) ? json("superseded") : json(nullptr);
  }
  const std::string code(tp::to_string(s.code));
  tally[code] = tally[code].get<int>() + 1;
  if (s.code != tp::StatusCode::ok) exit_code = std::max(exit_code, 1);
  return out;
}

int run_request(const RequestArgs& a) {
  client::Interrupts interrupts;  // before any thread: Ctrl-C must still delete the participant
  std::vector<std::string> lines;
  if (!read_inputs(a, lines)) {
    std::cerr << "poinsot request: cannot open " << a.input << "\n";
    return 2;
  }
  std::vector<Pending> pending = build_requests(a, lines);

  auto backend =
      a.transport.empty() ? tp::backend_from_env(tp::Backend::fastdds) : tp::backend_from_string(a.transport);
  if (!backend) {
    std::cerr << "poinsot request: " << backend.error().message() << "\n";
    return 2;
  }
  client::RequesterOptions ro;
  ro.backend = *backend;
  ro.participant.domain_id = a.domain_id;
  ro.participant.name = "poinsot-request";
  ro.participant.config_file = a.dds_config;
  ro.participant.security = client::security_from_flags(a.security_dir, a.security_identity, a.security_log);
  if (ro.participant.security.enabled()) {
    std::cerr << "poinsot request: DDS Security on (identity " << ro.participant.security.identity_cert << ")\n";
  }
  ro.on_write_error = [](const tp::ManeuverRequest& r, const tp::Error& e) {
    std::cerr << "poinsot request: write " << r.request_id << ": " << e.message() << "\n";
  };
  auto requester = client::Requester::create(std::move(ro));
  if (!requester) {
    std::cerr << "poinsot request: " << requester.error().message() << "\n";
    return 2;
  }
  client::Requester& req = **requester;
  for (Pending& p : pending) {
    if (p.request) p.handle = req.add(*p.request);
  }
  if (!req.wait_for_planner(seconds(a.wait_planner_s))) {
    std::cerr << "poinsot request: no planner matched after " << a.wait_planner_s << " s; sending anyway\n";
  }

  const auto start = Clock::now();
  const auto deadline = start + seconds(a.timeout_s);
  const client::ResendPolicy policy{seconds(a.resend_period_s), true};
  // The first request probes (client/requester.hpp); only then are the others written, so a burst is never
  // written into the void.
  const auto probe = std::find_if(pending.begin(), pending.end(), [](const Pending& p) { return p.request; });
  bool interrupted = false;
  if (probe != pending.end()) {
    interrupted = req.probe(probe->handle, policy.period, deadline, &interrupts) == client::Outcome::interrupted;
  }
  for (auto it = pending.begin(); it != pending.end() && !interrupted; ++it) {
    if (it->request && it != probe) req.send(it->handle);
  }
  if (!interrupted) {
    interrupted = req.collect(policy, deadline, &interrupts, [&](const client::Requester::View& v) {
      return std::all_of(pending.begin(), pending.end(), [&](const Pending& p) {
        if (!p.request) return true;
        const client::Tracked& t = v.requests[p.handle];
        if (!t.status) return false;
        return !a.wait_profile || t.status->code != tp::StatusCode::ok || t.profile || v.superseded(p.handle);
      });
    }) == client::Outcome::interrupted;
  }

  int exit_code = 0;
  std::vector<double> latencies_ms;
  json tally = {{"ok", 0},      {"rejected", 0},       {"failed", 0},
                {"timeout", 0}, {"local_rejected", 0}, {"duplicate_statuses", 0}};
  req.inspect([&](const client::Requester::View& v) {
    for (const Pending& p : pending) {
      std::cout << answer_line(p, v, a.wait_profile, tally, exit_code, latencies_ms).dump() << '\n';
    }
  });
  const client::Counters c = req.counters();
  const auto local = tally["local_rejected"].get<std::size_t>();
  const json summary = {{"requests", pending.size()},
                        {"sent", pending.size() - local},
                        {"resends", c.resends},
                        {"write_errors", c.write_errors},
                        {"ok", tally["ok"]},
                        {"rejected", tally["rejected"]},
                        {"failed", tally["failed"]},
                        {"timeout", tally["timeout"]},
                        {"local_rejected", local},
                        {"status_samples", c.status_samples},
                        {"duplicate_statuses", tally["duplicate_statuses"]},
                        {"latency_ms_p50", client::percentile(latencies_ms, 0.5)},
                        {"latency_ms_p99", client::percentile(latencies_ms, 0.99)},
                        {"latency_ms_max", client::percentile(latencies_ms, 1.0)},
                        {"elapsed_s", std::chrono::duration<double>(Clock::now() - start).count()},
                        {"transport", std::string(tp::to_string(req.backend()))},
                        {"interrupted", interrupted}};
  if (a.summary_file.empty()) {
    std::cerr << "summary: " << summary.dump() << '\n';
  } else {
    std::ofstream(a.summary_file) << summary.dump() << '\n';
  }
  std::cout << std::flush;
  return interrupted ? 130 : exit_code;
}

}  // namespace

void add_request_command(CLI::App& app) {
  auto a = std::make_shared<RequestArgs>();
  CLI::App* cmd = app.add_subcommand("request", "Send manoeuvre requests to a running planner over DDS");
  cmd->footer(kRequestHelp);
  cmd->add_option("-i,--input", a->input, "JSON Lines file ('-' or absent: stdin)");
  cmd->add_option("--json", a->json_lines, "a request as one JSON object (repeatable; replaces --input)");
  cmd->add_option("--spacecraft", a->spacecraft, "spacecraft_id when a line names none")->capture_default_str();
  cmd->add_option("--requester", a->requester, "requester name (default poinsot-request-<pid>)");
  cmd->add_option("--domain", a->domain_id, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  cmd->add_option("--transport", a->transport, "fastdds | cyclonedds (default: $POINSOT_TRANSPORT, else fastdds)");
  cmd->add_option("--dds-config", a->dds_config, "vendor XML (default: the project's loopback-only config)");
  cmd->add_option("--timeout", a->timeout_s, "give up waiting after this many seconds")->capture_default_str();
  cmd->add_option("--resend-period", a->resend_period_s, "re-send unanswered requests this often [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--wait-planner", a->wait_planner_s, "wait this long for a planner to match [s]")
      ->capture_default_str();
  cmd->add_option("--repeat", a->repeat, "send each request N times under distinct ids")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("!--no-profile", a->wait_profile, "do not wait for the profile, only for the status");
  cmd->add_option("--epoch", a->epoch_s, "epoch_s when a line names none [s]")->capture_default_str();
  cmd->add_option("--sample-period", a->sample_period_s, "sampled copy in the profile every N s (0 = none)");
  cmd->add_option("--summary", a->summary_file, "write the summary JSON here instead of stderr");
  cmd->add_option("--security-dir", a->security_dir, "DDS Security credentials directory (default: security off)");
  cmd->add_option("--security-identity", a->security_identity, "identity in --security-dir")->capture_default_str();
  cmd->add_option("--security-log", a->security_log, "Fast DDS security log file (refused handshakes)");
  cmd->final_callback([a]() { throw CLI::RuntimeError(run_request(*a)); });
}

}  // namespace poinsot::tools
