// bench_fleet_load: many spacecraft served by one planner (bench/run_bus_bench.sh, bench/README.md). Simulates
// --spacecraft ids (<prefix>000, <prefix>001, ...) each sending one request per 1/--rate-hz seconds, phases staggered
// evenly across the period, for --duration seconds, over poinsot::transport (the same library and topic QoS as the
// components and `poinsot request`). Every status and profile is tracked per request; a request without a status
// for --resend-period seconds is re-sent with the same request_id (the planner answers each id once, also after a
// restart: docs/planner.md). After the last scheduled request it waits up to --drain seconds for the stragglers.
//
// Re-send policy: per request (poinsot::client::ResendPolicy with only_when_quiet = false). `poinsot request`
// instead waits for the whole bus to go quiet before re-sending, which suits one burst; with a fleet the statuses
// of fresh requests never stop, so that rule would hold the unanswered ones of a planner restart back for ten
// periods.
//
// Prints one JSON line on stdout (sent, answered, lost, duplicates, latency, rates; see the end of run()); with
// --answers-log, one line per answered request, in arrival order: "<unix time s> <spacecraft> <request_id> <sends>
// <latency ms>", so that a harness can time a restart against the answers.
// Exit status: 0 when every request was answered, 3 when any was lost, 2 on a command-line or transport error,
// 130 when interrupted (SIGINT/SIGTERM; the participant is still deleted).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "poinsot/client/requester.hpp"
#include "poinsot/transport/transport.hpp"

namespace {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;

struct Args {
  int domain_id = -1;
  std::string transport;
  int spacecraft = 100;
  double rate_hz = 1.0;  ///< requests per second per spacecraft
  double duration_s = 30.0;
  double resend_period_s = 1.0;
  double drain_s = 15.0;
  double wait_planner_s = 10.0;
  double settle_s = 1.0;
  std::string prefix = "sc-";
  std::string method = "auto";
  std::string answers_log;
};

// The paper's manoeuvre (6.6)-(6.7), T = 60 s, the same request as bench/run_bus_bench.sh's REQ_BASE.
tp::ManeuverRequest paper_request(const std::string& method) {
  tp::ManeuverRequest r;
  r.q0 = {0.79509256194387445, 0.2980972113136322, -0.39749628143968069, 0.34779674637665642};
  r.w0_rad_s = {0.0045649999999999996, -0.00398, -0.0050000000000000001};
  r.qT = {0.84436290552569382, 0.39839012480118052, -0.32601353643525854, 0.14849837135162386};
  r.wT_rad_s = {0.0, 0.0, -0.0098333333333333328};
  r.T_s = 60.0;
  r.method = method;
  return r;
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int run(const Args& a) {
  poinsot::client::Interrupts interrupts;  // before any middleware thread: the participant is always deleted
  const long rounds = std::lround(a.duration_s * a.rate_hz);
  const long total = rounds * a.spacecraft;
  if (rounds < 1 || total > 2'000'000) {
    std::cerr << "bench_fleet_load: " << total << " requests (" << rounds << " rounds): need 1..2000000\n";
    return 2;
  }
  auto backend =
      a.transport.empty() ? tp::backend_from_env(tp::Backend::fastdds) : tp::backend_from_string(a.transport);
  if (!backend) {
    std::cerr << "bench_fleet_load: " << backend.error().message() << "\n";
    return 2;
  }
  poinsot::client::RequesterOptions ro;
  ro.backend = *backend;
  ro.participant.domain_id = a.domain_id;
  ro.participant.name = "bench-fleet-load";
  ro.on_write_error = [](const tp::ManeuverRequest& r, const tp::Error& e) {
    std::cerr << "bench_fleet_load: write " << r.request_id << ": " << e.message() << "\n";
  };
  auto created = poinsot::client::Requester::create(std::move(ro));
  if (!created) {
    std::cerr << "bench_fleet_load: " << created.error().message() << "\n";
    return 2;
  }
  poinsot::client::Requester& req = **created;

  // Every request is registered up front, in due order (handle i = the i-th due).
  const std::string requester = "fleet-" + std::to_string(getpid());
  const tp::ManeuverRequest base = paper_request(a.method);
  const auto n = static_cast<std::size_t>(total);
  for (long k = 0; k < rounds; ++k) {
    for (int s = 0; s < a.spacecraft; ++s) {
      char sc[32];
      std::snprintf(sc, sizeof sc, "%s%03d", a.prefix.c_str(), s);
      tp::ManeuverRequest r = base;
      r.spacecraft_id = sc;
      r.request_id = requester + "-" + sc + "-" + std::to_string(k);
      r.requester = requester;
      (void)req.add(std::move(r));
    }
  }
  if (!req.wait_for_planner(seconds(a.wait_planner_s))) {
    std::cerr << "bench_fleet_load: no planner matched within " << a.wait_planner_s << " s\n";
    return 2;
  }
  // A writer can report the match before the planner's reader has matched it back (then volatile samples are
  // dropped and come back as 1 s re-sends); the fleet is measured in steady state, so let discovery settle.
  std::this_thread::sleep_for(seconds(a.settle_s));

  const auto start = Clock::now();
  const double start_unix_s = unix_now_s();
  const double period_s = 1.0 / a.rate_hz;
  std::vector<Clock::time_point> due(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t round = i / static_cast<std::size_t>(a.spacecraft);  // whole periods
    const std::size_t slot = i % static_cast<std::size_t>(a.spacecraft);   // this spacecraft's phase
    due[i] = start + seconds((static_cast<double>(round) + static_cast<double>(slot) / a.spacecraft) * period_s);
  }
  const poinsot::client::ResendPolicy policy{seconds(a.resend_period_s), false};
  const auto hard_deadline = due.back() + seconds(a.drain_s);

  std::size_t next = 0;  // first request not yet sent
  auto next_scan = start;
  bool interrupted = false;
  // Bounded by hard_deadline (the last due time plus the drain).
  for (;;) {
    const auto now = Clock::now();
    while (next < n && due[next] <= now) req.send(next++);
    if (now >= next_scan) {
      next_scan = now + std::chrono::milliseconds(20);
      req.resend_due(policy, now);
      if (next == n && req.outstanding() == 0) break;
    }
    if (now >= hard_deadline) break;
    auto wake = next_scan;
    if (next < n) wake = std::min(wake, due[next]);
    if (interrupts.wait(wake - Clock::now())) {
      interrupted = true;
      break;
    }
  }
  const auto end = Clock::now();
  if (!interrupted) req.end_answered(std::chrono::milliseconds(300));  // the last answers' request instances
  const poinsot::client::Counters c = req.counters();

  // Figures, under the lock: the readers are still alive and may call back.
  return req.inspect([&](const poinsot::client::Requester::View& v) {
    const auto& requests = v.requests;
    std::vector<double> latency_ms, latency_once_ms;
    std::uint64_t answered = 0, ok = 0, duplicates = 0, profiles = 0, resent_requests = 0;
    Clock::time_point first_answer = Clock::time_point::max(), last_answer{};
    std::vector<std::size_t> answered_order;
    for (std::size_t i = 0; i < next; ++i) {
      const poinsot::client::Tracked& r = requests[i];
      if (r.sends > 1) ++resent_requests;
      if (!r.status) continue;
      ++answered;
      if (r.status->code == tp::StatusCode::ok) ++ok;
      if (r.profile) ++profiles;
      duplicates += static_cast<std::uint64_t>(r.statuses - 1);
      const double l = std::chrono::duration<double, std::milli>(r.status_at - r.first_sent).count();
      latency_ms.push_back(l);
      if (r.sends == 1) latency_once_ms.push_back(l);
      first_answer = std::min(first_answer, r.status_at);
      last_answer = std::max(last_answer, r.status_at);
      answered_order.push_back(i);
    }
    std::sort(answered_order.begin(), answered_order.end(),
              [&](std::size_t x, std::size_t y) { return requests[x].status_at < requests[y].status_at; });
    double gap_max_s = 0.0;
    for (std::size_t j = 1; j < answered_order.size(); ++j) {
      gap_max_s = std::max(gap_max_s, std::chrono::duration<double>(requests[answered_order[j]].status_at -
                                                                    requests[answered_order[j - 1]].status_at)
                                          .count());
    }
    if (!a.answers_log.empty()) {
      std::ofstream log(a.answers_log);
      if (!log) {
        std::cerr << "bench_fleet_load: cannot write " << a.answers_log << "\n";
        return 2;
      }
      char line[256];
      for (std::size_t i : answered_order) {
        const poinsot::client::Tracked& r = requests[i];
        std::snprintf(line, sizeof line, "%.6f %s %s %d %.3f\n", r.status_unix_s, r.request.spacecraft_id.c_str(),
                      r.request.request_id.c_str(), r.sends,
                      std::chrono::duration<double, std::milli>(r.status_at - r.first_sent).count());
        log << line;
      }
    }
    const auto span_s = [](Clock::time_point x, Clock::time_point y) {
      return std::chrono::duration<double>(y - x).count();
    };
    const double send_span_s = next > 1 ? span_s(requests[0].first_sent, requests[next - 1].first_sent) : 0.0;
    const double answer_span_s = answered > 1 ? span_s(first_answer, last_answer) : 0.0;
    const std::uint64_t sent = next;
    using poinsot::client::percentile;
    const nlohmann::json out = {
        {"transport", std::string(tp::to_string(*backend))},
        {"spacecraft", a.spacecraft},
        {"rate_hz_per_spacecraft", a.rate_hz},
        {"duration_s", a.duration_s},
        {"scheduled", n},
        {"sent", sent},
        {"writes", sent + c.resends},
        {"resends", c.resends},
        {"resent_requests", resent_requests},
        {"write_errors", c.write_errors},
        {"ended", c.ended},
        {"end_errors", c.end_errors},
        {"answered", answered},
        {"ok", ok},
        {"lost", sent - answered},
        {"duplicates", duplicates},
        {"status_samples", c.status_samples},
        {"profiles", profiles},
        {"profile_samples", c.profile_samples},
        {"latency_ms_p50", percentile(latency_ms, 0.5)},
        {"latency_ms_p99", percentile(latency_ms, 0.99)},
        {"latency_ms_max", percentile(latency_ms, 1.0)},
        {"sent_once_latency_ms_p50", percentile(latency_once_ms, 0.5)},
        {"sent_once_latency_ms_max", percentile(latency_once_ms, 1.0)},
        // (n - 1) intervals over the span between the first and the last event
        {"send_rate_hz", send_span_s > 0 ? static_cast<double>(sent - 1) / send_span_s : 0.0},
        {"answer_rate_hz", answer_span_s > 0 ? static_cast<double>(answered - 1) / answer_span_s : 0.0},
        {"status_gap_max_s", gap_max_s},
        {"start_unix_s", start_unix_s},
        {"elapsed_s", span_s(start, end)},
        {"interrupted", interrupted}};
    std::cout << out.dump() << std::endl;
    if (interrupted) return 130;
    return sent == answered && sent == n ? 0 : 3;
  });
}

}  // namespace

static int run_main(int argc, char** argv) {
  Args a;
  CLI::App app{"Many spacecraft, one request per period each, against a running poinsot-planner (bench/README.md)"};
  app.add_option("--domain", a.domain_id, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--transport", a.transport, "fastdds | cyclonedds (default: $POINSOT_TRANSPORT, else fastdds)");
  app.add_option("--spacecraft", a.spacecraft, "number of spacecraft ids")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--rate-hz", a.rate_hz, "requests per second per spacecraft")
      ->check(CLI::Range(0.001, 1000.0))
      ->capture_default_str();
  app.add_option("--duration", a.duration_s, "sending time [s]")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  app.add_option("--resend-period", a.resend_period_s, "re-send a request without a status after this long [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--drain", a.drain_s, "after the last request, wait this long for missing statuses [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-planner", a.wait_planner_s, "wait this long for a planner to match [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--settle", a.settle_s, "wait this long after the match before the first request [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--prefix", a.prefix, "spacecraft ids are <prefix>000, <prefix>001, ...")->capture_default_str();
  app.add_option("--method", a.method,
                 "the requests' method (the planner checks it; empty: the planner's default_method)")
      ->capture_default_str();
  app.add_option("--answers-log", a.answers_log, "write one line per answered request here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run(a);
}

int main(int argc, char** argv) {
  try {
    return run_main(argc, argv);
  } catch (const std::exception& e) {
    // Nothing may end the process without a word (bad_alloc, a CLI11 or vendor exception): say what, exit 2.
    std::cerr << "bench_fleet_load: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "bench_fleet_load: unknown error\n";
  }
  return 2;
}
