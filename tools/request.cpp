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
#include <mutex>
#include <optional>
#include <string>
#include <thread>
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
  {"id":..., "request_id":..., "status":"ok"|"rejected"|"failed"|"cancelled"|"timeout", "error":{"code","message"},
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
  The planner's "accepted" status is not an answer: it shows as "accepted_ms" (first send to accepted) when
  seen; a "cancelled" status after the answer (a cancel or abort) shows as "latest_status".
epoch_s: seconds on the mission clock (UNIX time, or the simulator's poinsot/clock); 0 (the default) = as soon
  as possible: the planner picks its answer time plus its lead, and the profile's "epoch_s" says which.
  --from-telemetry: q0 and w0 come from the spacecraft's latest telemetry, propagated to epoch = telemetry time +
  --lead (along the profile being flown, or at the constant rate when idle): a re-plan mid-manoeuvre.
Commands (instead of requests): --cancel ID drops request ID, planned or flying (the sim holds attitude), and
  waits for the planner's "cancelled" status of ID; --abort stops the spacecraft now (flight and queue).
  One JSON line: {"command":"cancel"|"abort","command_id","target_request_id","status":"cancelled"|"sent"|"timeout"}.
Exit status: 0 when every answer is ok, 1 when any is rejected or failed, 3 when any timed out, 2 on a
  command-line, I/O or transport error. A summary JSON line goes to stderr (or --summary FILE): the tallies,
  latency percentiles, "elapsed_s" (start of sending to the last answer), "probe_s" (to the probe's answer:
  discovery and the planner's history for a new reader) and "burst_s" (the probe's answer to the last answer:
  the requests after the probe, the planner's throughput).)";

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
  std::string cancel_id;        ///< --cancel: the request to cancel
  bool abort = false;           ///< --abort
  bool from_telemetry = false;  ///< --from-telemetry
  double lead_s = 1.0;          ///< --lead: from-telemetry epoch = telemetry time + this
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
  if (t.accepted_at) {
    out["accepted_ms"] = std::chrono::duration<double, std::milli>(*t.accepted_at - t.first_sent).count();
  }
  if (t.latest && t.latest->code != s.code) out["latest_status"] = std::string(tp::to_string(t.latest->code));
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

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// --cancel ID / --abort: the command, then (cancel) the planner's cancelled status of ID.
int run_command(const RequestArgs& a, client::Requester& req, client::Interrupts& interrupts) {
  tp::ManeuverCommand c;
  c.spacecraft_id = a.spacecraft;
  c.requester = a.requester.empty() ? "poinsot-request-" + std::to_string(getpid()) : a.requester;
  // Unique per command (receivers act on a command_id once): process and time, the requester's name cut to fit.
  const std::string suffix = std::string(a.abort ? "-abort-" : "-cancel-") + std::to_string(getpid()) + "-" +
                             std::to_string(static_cast<long long>(unix_now_s() * 1000.0));
  c.command_id = c.requester.substr(0, tp::kMaxIdLength - std::min(suffix.size(), tp::kMaxIdLength)) + suffix;
  c.kind = a.abort ? tp::CommandKind::abort : tp::CommandKind::cancel;
  c.target_request_id = a.abort ? std::string() : a.cancel_id;
  c.issued_s = unix_now_s();
  json out = {{"command", std::string(tp::to_string(c.kind))},
              {"command_id", c.command_id},
              {"spacecraft_id", c.spacecraft_id},
              {"target_request_id", c.target_request_id}};
  client::Requester::Handle h = 0;
  if (!a.abort) {
    tp::ManeuverRequest target;  // never sent: it registers ID so that its statuses are recorded
    target.spacecraft_id = a.spacecraft;
    target.request_id = a.cancel_id;
    h = req.add(target);
  }
  if (tp::Status st = req.send_command(c, seconds(a.wait_planner_s)); !st) {
    std::cerr << "poinsot request: command not written: " << st.error().message() << "\n";
    return 2;
  }
  if (a.abort) {
    out["status"] = "sent";
    std::cout << out.dump() << std::endl;
    return 0;
  }
  const auto deadline = Clock::now() + seconds(a.timeout_s);
  bool cancelled = false;
  auto next_send = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    cancelled = req.inspect([&](const client::Requester::View& v) {
      const client::Tracked& t = v.requests[h];
      return t.latest && t.latest->code == tp::StatusCode::cancelled;
    });
    if (cancelled || interrupts.wait(std::chrono::milliseconds(20))) break;
    if (Clock::now() >= next_send) {  // no acknowledgement yet: the same command again (acted on once)
      if (tp::Status st = req.send_command(c, seconds(a.wait_planner_s)); !st) break;
      next_send = Clock::now() + std::chrono::seconds(1);
    }
  }
  req.inspect([&](const client::Requester::View& v) {
    const client::Tracked& t = v.requests[h];
    out["status"] = cancelled ? "cancelled" : "timeout";
    if (t.latest) out["error"] = {{"code", t.latest->error_code}, {"message", t.latest->error_message}};
    return 0;
  });
  std::cout << out.dump() << std::endl;
  return cancelled ? 0 : 3;
}

// The state to plan from (--from-telemetry): the newest telemetry of the spacecraft, propagated to epoch_s along
// the profile it is flying (the sim tracks it to 1e-9), or at its constant rate when idle (ε = 0: exact).
struct PlanFrom {
  double epoch_s = 0.0;
  tp::Quaternion q0{};
  tp::Vector3 w0{};
  std::string flying;  ///< the request being flown at telemetry time; empty = idle
};

std::optional<PlanFrom> plan_from_telemetry(const RequestArgs& a, client::Requester& req, std::string& error) {
  std::mutex m;
  std::optional<tp::AttitudeTelemetry> latest;
  std::map<std::string, tp::ReferenceProfile> profiles;  // by request_id (keep-last 1 per spacecraft: the current)
  auto tr = req.participant().create_reader<tp::AttitudeTelemetry>([&](const tp::AttitudeTelemetry& t) {
    if (t.spacecraft_id != a.spacecraft) return;
    std::lock_guard lock(m);
    if (!latest || t.t_s >= latest->t_s) latest = t;
  });
  auto pr = req.participant().create_reader<tp::ReferenceProfile>([&](const tp::ReferenceProfile& p) {
    if (p.spacecraft_id != a.spacecraft) return;
    std::lock_guard lock(m);
    profiles[p.request_id] = p;
  });
  if (!tr || !pr) {
    error = "cannot create the telemetry and profile readers";
    return std::nullopt;
  }
  // Two samples apart, so that the sample is current, and the profile it flies in hand: the profile is the
  // planner's transient-local history, which reaches a late reader on its own schedule (a Fast DDS writer sends it
  // after the reader's first acknack, later than the simulator's next telemetry sample).
  const auto deadline = Clock::now() + seconds(a.wait_planner_s);
  int seen = 0;
  double first_t = 0.0;
  while (Clock::now() < deadline) {
    {
      std::lock_guard lock(m);
      if (latest && seen == 0) {
        first_t = latest->t_s;
        seen = 1;
      }
      const bool current = latest && seen == 1 && latest->t_s > first_t;
      if (current && (latest->request_id.empty() || profiles.count(latest->request_id) != 0)) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::lock_guard lock(m);
  if (!latest) {
    error = "no telemetry of " + a.spacecraft + " within " + std::to_string(a.wait_planner_s) + " s";
    return std::nullopt;
  }
  PlanFrom out;
  out.epoch_s = latest->t_s + a.lead_s;
  out.flying = latest->request_id;
  solver::Quat q = solver::from_wxyz(latest->q).normalized();
  solver::Vec3 w(latest->w_rad_s[0], latest->w_rad_s[1], latest->w_rad_s[2]);
  double coast_from_s = latest->t_s;
  if (!latest->request_id.empty()) {
    const auto it = profiles.find(latest->request_id);
    if (it == profiles.end()) {
      error = "telemetry flies " + latest->request_id + " but its profile was not received within " +
              std::to_string(a.wait_planner_s) + " s";
      return std::nullopt;
    }
    auto law = tp::to_solver_profile(it->second);
    if (!law) {
      error = "profile " + latest->request_id + ": " + std::string(law.error().message());
      return std::nullopt;
    }
    const double end_s = it->second.epoch_s + it->second.T_s;
    const solver::KinematicState k = law.value().at(std::min(out.epoch_s, end_s) - it->second.epoch_s);
    q = k.q;
    w = k.w;
    coast_from_s = std::min(out.epoch_s, end_s);
  }
  // Constant body rate after that: Λ(t + d) = Λ(t)∘exp(ω d / 2).
  const double d = out.epoch_s - coast_from_s;
  const double angle = w.norm() * d;
  if (angle > 0.0) q = (q * solver::Quat(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
  out.q0 = solver::to_wxyz(q);
  out.w0 = {w.x(), w.y(), w.z()};
  return out;
}

int run_request(const RequestArgs& a) {
  client::Interrupts interrupts;  // before any thread: Ctrl-C must still delete the participant
  const bool command = a.abort || !a.cancel_id.empty();
  std::vector<std::string> lines;
  if (!command && !read_inputs(a, lines)) {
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
  if (command) return run_command(a, req, interrupts);
  if (a.from_telemetry) {
    std::string error;
    const auto from = plan_from_telemetry(a, req, error);
    if (!from) {
      std::cerr << "poinsot request: --from-telemetry: " << error << "\n";
      return 2;
    }
    std::cerr << "poinsot request: planning from telemetry" << (from->flying.empty() ? " (idle)" : " (flying ")
              << from->flying << (from->flying.empty() ? "" : ")") << ", epoch " << std::fixed << from->epoch_s
              << " s\n";
    for (Pending& p : pending) {
      if (!p.request) continue;
      p.request->q0 = from->q0;
      p.request->w0_rad_s = from->w0;
      p.request->epoch_s = from->epoch_s;
    }
  }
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
  const auto probed = Clock::now();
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
  // The answered requests' instances are ended as they are acknowledged (client/requester.hpp); the last ones'
  // acknowledgements may still be on their way (a heartbeat period, 0.1 s). Without this, each would stay in every
  // Fast DDS request reader for good (a reader never frees the instance of a writer that went away).
  // elapsed_s is the time to the answers, as it always was: the wait below is housekeeping, not the planner's.
  const auto collected = Clock::now();
  if (!interrupted) req.end_answered(std::chrono::milliseconds(300));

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
                        {"elapsed_s", std::chrono::duration<double>(collected - start).count()},
                        {"probe_s", std::chrono::duration<double>(probed - start).count()},
                        {"burst_s", std::chrono::duration<double>(collected - probed).count()},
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
  cmd->add_option("--cancel", a->cancel_id, "send a cancel command for this request_id (no requests)");
  cmd->add_flag("--abort", a->abort, "send an abort command: stop the spacecraft now (no requests)");
  cmd->add_flag("--from-telemetry", a->from_telemetry,
                "q0, w0 and epoch from the spacecraft's latest telemetry (re-plan; overrides the lines')");
  cmd->add_option("--lead", a->lead_s, "--from-telemetry: epoch = telemetry time + this [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->final_callback([a]() { throw CLI::RuntimeError(run_request(*a)); });
}

}  // namespace poinsot::tools
