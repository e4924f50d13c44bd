// `poinsot request`: publishes manoeuvre requests to a running planner over DDS, waits for each status (and
// profile), prints one JSON answer per request, in input order.
//
// Delivery: requests are volatile, so a request written while no planner listens, or to a planner that is killed
// before answering, is lost. The tool therefore re-sends every request that has no status yet, with the same
// request_id, until --timeout (policy in run_request); the planner answers each id once (it de-duplicates).
// That is how a killed-and-restarted planner still answers every request (docs/planner.md).
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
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

struct Pending {
  std::optional<json> id;
  std::optional<tp::ManeuverRequest> request;  ///< empty when the line was rejected locally
  json local_answer;
  std::size_t order = 0;  ///< send order among requests of the same spacecraft
  Clock::time_point first_sent{};
  Clock::time_point last_sent{};
  int sends = 0;
};

struct Received {
  std::optional<tp::ManeuverStatus> status;
  Clock::time_point status_at{};
  int statuses = 0;
  std::optional<tp::ReferenceProfile> profile;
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
  std::map<std::string, std::size_t> per_spacecraft;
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
      p.order = per_spacecraft[r.spacecraft_id]++;
      p.request = std::move(r);
      out.push_back(std::move(p));
    }
  }
  return out;
}

json profile_json(const tp::ReferenceProfile& p) {
  return {{"method", p.method},
          {"J", p.J_rad2_s3},
          {"J_nd", p.J_nd},
          {"peak_eps_rad_s2", p.peak_eps_rad_s2},
          {"peak_w_rad_s", p.peak_w_rad_s},
          {"bc_residual", p.bc_residual},
          {"epoch_s", p.epoch_s},
          {"T_s", p.T_s}};
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[std::min(i, v.size() - 1)];
}

int run_request(const RequestArgs& a) {
  // Ctrl-C must delete the participant (a killed DDS process leaves files in /dev/shm): take the signals
  // synchronously and poll for them in the wait loop below. No thread exists yet at this point.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::vector<std::string> lines;
  if (!read_inputs(a, lines)) {
    std::cerr << "poinsot request: cannot open " << a.input << "\n";
    return 2;
  }
  std::vector<Pending> pending = build_requests(a, lines);

  tp::Backend backend = tp::Backend::fastdds;
  {
    auto b = a.transport.empty() ? tp::backend_from_env(tp::Backend::fastdds) : tp::backend_from_string(a.transport);
    if (!b) {
      std::cerr << "poinsot request: " << b.error().message() << "\n";
      return 2;
    }
    backend = *b;
  }
  tp::ParticipantOptions po;
  po.domain_id = a.domain_id;
  po.name = "poinsot-request";
  po.config_file = a.dds_config;
  if (!a.security_dir.empty()) {
    po.security = tp::security_from_dir(a.security_dir, a.security_identity);
    po.security.log_file = a.security_log;
    std::cerr << "poinsot request: DDS Security on (identity " << po.security.identity_cert << ")\n";
  }
  auto participant = tp::make_participant(backend, po);
  if (!participant) {
    std::cerr << "poinsot request: " << participant.error().message() << "\n";
    return 2;
  }

  std::mutex m;
  std::map<std::string, Received> received;                 // by spacecraft_id + '\x1f' + request_id
  std::map<std::string, std::size_t> index;                 // same key -> position in `pending`
  std::map<std::string, std::size_t> newest_profile_order;  // per spacecraft: latest of our requests with a profile
  std::uint64_t status_samples = 0;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (pending[i].request) index[pending[i].request->spacecraft_id + '\x1f' + pending[i].request->request_id] = i;
  }
  const auto key_of = [](const std::string& sc, const std::string& rid) { return sc + '\x1f' + rid; };

  auto status_reader =
      (*participant)->create_reader<tp::ManeuverStatus>(tp::TopicId::maneuver_status, [&](const tp::ManeuverStatus& s) {
        std::lock_guard lock(m);
        const std::string key = key_of(s.spacecraft_id, s.request_id);
        if (!index.contains(key)) return;  // someone else's request (statuses are transient-local)
        ++status_samples;
        Received& r = received[key];
        ++r.statuses;
        if (!r.status) {
          r.status = s;
          r.status_at = Clock::now();
        }
      });
  auto profile_reader =
      (*participant)
          ->create_reader<tp::ReferenceProfile>(tp::TopicId::reference_profile, [&](const tp::ReferenceProfile& p) {
            std::lock_guard lock(m);
            const std::string key = key_of(p.spacecraft_id, p.request_id);
            const auto it = index.find(key);
            if (it == index.end()) return;
            received[key].profile = p;
            auto& newest = newest_profile_order[p.spacecraft_id];
            newest = std::max(newest, pending[it->second].order + 1);
          });
  auto writer = (*participant)->create_writer<tp::ManeuverRequest>();
  if (!status_reader || !profile_reader || !writer) {
    std::cerr << "poinsot request: cannot create the DDS endpoints\n";
    return 2;
  }
  // Volatile requests written before a planner matched are lost; wait for one (re-sending covers the rest).
  const bool matched =
      writer->wait_for_matched(1, std::chrono::milliseconds(static_cast<long>(a.wait_planner_s * 1000.0)));
  if (!matched) std::cerr << "poinsot request: no planner matched after " << a.wait_planner_s << " s; sending anyway\n";

  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.timeout_s));
  const auto resend = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.resend_period_s));
  std::uint64_t resends = 0, write_errors = 0;
  const auto send = [&](Pending& p) {
    const auto now = Clock::now();
    if (p.sends == 0) p.first_sent = now;
    p.last_sent = now;
    ++p.sends;
    if (auto s = writer->write(*p.request); !s) {
      ++write_errors;
      std::cerr << "poinsot request: write " << p.request->request_id << ": " << s.error().message() << "\n";
    }
  };
  // A writer can report "matched" before the planner's reader has matched it back; samples written in that window
  // are historical to the planner's volatile reader and are dropped (Fast DDS drops them all, Cyclone mostly not).
  // Nothing we can observe closes that window, so the first request is a probe: re-sent with a doubling period
  // (20 ms up to the resend period, same id: the planner answers it once) until any status of ours arrives, and
  // only then are the others written. A burst is then never written into the void, and a single request costs
  // tens of milliseconds instead of a re-send period when its first write is lost.
  const auto probe_it = std::find_if(pending.begin(), pending.end(), [](const Pending& p) { return p.request; });
  Pending* const probe = probe_it == pending.end() ? nullptr : &*probe_it;
  bool interrupted = false;
  std::uint64_t probe_resends = 0;
  if (probe != nullptr) {
    send(*probe);
    auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(20));
    auto next = Clock::now() + period;
    for (;;) {
      {
        std::lock_guard lock(m);
        if (status_samples > 0) break;
      }
      const auto now = Clock::now();
      if (now >= deadline) break;
      if (now >= next) {
        send(*probe);
        ++probe_resends;
        period = std::min(2 * period, resend);
        next = now + period;
      }
      const timespec poll{0, 2'000'000};
      if (sigtimedwait(&signals, nullptr, &poll) > 0) {
        interrupted = true;
        break;
      }
    }
  }
  resends += probe_resends;
  for (Pending& p : pending) {
    if (p.request && &p != probe && !interrupted) send(p);
  }

  const auto complete = [&](const Pending& p) {
    const auto it = received.find(key_of(p.request->spacecraft_id, p.request->request_id));
    if (it == received.end() || !it->second.status) return false;
    if (!a.wait_profile || it->second.status->code != tp::StatusCode::ok || it->second.profile) return true;
    const auto n = newest_profile_order.find(p.request->spacecraft_id);
    return n != newest_profile_order.end() && n->second > p.order + 1;  // superseded by a later one of ours
  };
  // Re-send policy. While statuses keep arriving the planner is alive and busy: re-sending then only adds load.
  // So an unanswered request is re-sent when no status at all arrived for a resend period (planner dead,
  // restarting, or the request lost), or when it has waited ten periods regardless.
  std::uint64_t seen_status_samples = 0;
  auto last_status_progress = Clock::now();
  while (!interrupted) {
    bool all_done = true;
    const auto now = Clock::now();
    {
      std::lock_guard lock(m);
      if (status_samples != seen_status_samples) {
        seen_status_samples = status_samples;
        last_status_progress = now;
      }
      const bool quiet = now - last_status_progress >= resend;
      for (Pending& p : pending) {
        if (!p.request || complete(p)) continue;
        all_done = false;
        const auto it = received.find(key_of(p.request->spacecraft_id, p.request->request_id));
        const bool has_status = it != received.end() && it->second.status;
        if (has_status) continue;
        const auto waited = now - p.last_sent;
        if ((quiet && waited >= resend) || waited >= 10 * resend) {
          send(p);
          ++resends;
        }
      }
    }
    if (all_done || now >= deadline) break;
    const timespec poll{0, 20'000'000};
    if (sigtimedwait(&signals, nullptr, &poll) > 0) {
      interrupted = true;
      break;
    }
  }

  int exit_code = 0;
  std::vector<double> latencies_ms;
  std::uint64_t ok = 0, rejected = 0, failed = 0, timeouts = 0, local = 0, duplicates = 0;
  {
    std::lock_guard lock(m);
    for (const Pending& p : pending) {
      json out;
      if (p.id) out["id"] = *p.id;
      if (!p.request) {
        out.update(p.local_answer);
        ++local;
        exit_code = std::max(exit_code, 1);
        std::cout << out.dump() << '\n';
        continue;
      }
      out["request_id"] = p.request->request_id;
      out["spacecraft_id"] = p.request->spacecraft_id;
      out["sends"] = p.sends;
      const auto it = received.find(key_of(p.request->spacecraft_id, p.request->request_id));
      if (it == received.end() || !it->second.status) {
        out["status"] = "timeout";
        out["statuses_received"] = 0;
        ++timeouts;
        exit_code = 3;
        std::cout << out.dump() << '\n';
        continue;
      }
      const Received& r = it->second;
      const tp::ManeuverStatus& s = *r.status;
      out["status"] = std::string(tp::to_string(s.code));
      if (s.code != tp::StatusCode::ok) out["error"] = {{"code", s.error_code}, {"message", s.error_message}};
      out["solve_time_us"] = s.solve_time_us;
      const double latency_ms = std::chrono::duration<double, std::milli>(r.status_at - p.first_sent).count();
      out["latency_ms"] = latency_ms;
      latencies_ms.push_back(latency_ms);
      out["statuses_received"] = r.statuses;
      duplicates += static_cast<std::uint64_t>(r.statuses - 1);
      if (r.profile) {
        out["profile"] = profile_json(*r.profile);
      } else {
        out["profile"] = (s.code == tp::StatusCode::ok && complete(p)) ? json("superseded") : json(nullptr);
      }
      if (s.code == tp::StatusCode::ok) ++ok;
      if (s.code == tp::StatusCode::rejected) ++rejected;
      if (s.code == tp::StatusCode::failed) ++failed;
      if (s.code != tp::StatusCode::ok) exit_code = std::max(exit_code, 1);
      std::cout << out.dump() << '\n';
    }
    json summary = {{"requests", pending.size()},
                    {"sent", pending.size() - local},
                    {"resends", resends},
                    {"write_errors", write_errors},
                    {"ok", ok},
                    {"rejected", rejected},
                    {"failed", failed},
                    {"timeout", timeouts},
                    {"local_rejected", local},
                    {"status_samples", status_samples},
                    {"duplicate_statuses", duplicates},
                    {"latency_ms_p50", percentile(latencies_ms, 0.5)},
                    {"latency_ms_p99", percentile(latencies_ms, 0.99)},
                    {"latency_ms_max", percentile(latencies_ms, 1.0)},
                    {"elapsed_s", std::chrono::duration<double>(Clock::now() - start).count()},
                    {"transport", std::string(tp::to_string(backend))},
                    {"interrupted", interrupted}};
    if (a.summary_file.empty()) {
      std::cerr << "summary: " << summary.dump() << '\n';
    } else {
      std::ofstream(a.summary_file) << summary.dump() << '\n';
    }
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
