// Operations (issue 13, items 1 and 2) against real planner, sim, monitor and `poinsot request` processes on
// localhost, over real DDS, each test on its own domain id (109..118; 105..108 are the operations topics' wire
// tests), all with the project's loopback-only configuration (nothing here overrides it). Label `operations`.
//
// Expected numbers and where they come from:
//  - stale_epoch / bad_epoch: the planner's defaults max_epoch_age_s = 1 s, max_epoch_lead_s = 86400 s
//    (docs/planner.md); the epochs sent are 5 s behind and 2 days ahead of UNIX time.
//  - epoch_s = 0: the planner's answer time + epoch_lead_s, so the profile's epoch lies between the requester's
//    start and end (UNIX time) plus the lead, to clock resolution.
//  - hold: the kinematic sim zeroes ω and flies ε = 0 (docs/sim.md), so the held attitude does not move at all; the
//    monitor's bound is 1e-9 rad.
//  - back to back: the second profile starts exactly at the first's end (epoch1 + T); RK4 at 100 Hz lands each
//    manoeuvre on its end state to ~1e-8 arcsec (test_components.cpp), bound 1e-3 arcsec.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "dds_test.hpp"
#include "poinsot/transport/transport.hpp"
#include "process.hpp"

namespace poinsot::itest {
namespace {

namespace tp = poinsot::transport;
using nlohmann::json;
using namespace std::chrono_literals;

class Operations : public DdsTest {};

constexpr double kTerminalBoundArcsec = 1e-3;

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The paper's manoeuvre (6.6)-(6.7), T = 60 s; `reverse` flies it back (from its end state to its start state).
json paper(const std::string& id, double epoch_s, bool reverse = false) {
  json q0 = {0.79509256194387445, 0.2980972113136322, -0.39749628143968069, 0.34779674637665642};
  json w0 = {0.0045649999999999996, -0.00398, -0.0050000000000000001};
  json qT = {0.84436290552569382, 0.39839012480118052, -0.32601353643525854, 0.14849837135162386};
  json wT = {0.0, 0.0, -0.0098333333333333328};
  if (reverse) {
    std::swap(q0, qT);
    std::swap(w0, wT);
  }
  return {{"id", id}, {"q0", q0}, {"w0_rad_s", w0}, {"qT", qT}, {"wT_rad_s", wT}, {"T_s", 60}, {"epoch_s", epoch_s}};
}

// `poinsot request` with `args`; its JSON answer lines.
std::vector<json> request(const std::string& dir, const std::string& name, int domain, const std::string& backend,
                          std::vector<std::string> args, int* exit_code = nullptr) {
  args.insert(args.begin(), "request");
  Process p(name, bin("poinsot"), with_domain(domain, args), dir, on(backend));
  const auto ex = p.wait(60s);
  EXPECT_TRUE(ex && ex->exited) << name << ": " << p.stderr_text();
  if (exit_code != nullptr) *exit_code = ex ? ex->code : -1;
  return json_lines(p.stdout_text());
}

// Telemetry of sc-1 as this test process receives it (a DDS reader of its own).
struct TelemetryLog {
  explicit TelemetryLog(int domain, tp::Backend backend) {
    tp::ParticipantOptions po;
    po.domain_id = domain;
    po.name = "test_operations";
    auto p = tp::make_participant(backend, po);
    if (!p) throw std::runtime_error(p.error().message());
    participant = std::move(*p);
    auto r = participant->create_reader<tp::AttitudeTelemetry>([this](const tp::AttitudeTelemetry& t) {
      std::lock_guard lock(m);
      samples.push_back(t);
    });
    if (!r) throw std::runtime_error("cannot create the telemetry reader");
    reader.emplace(std::move(*r));
  }
  std::vector<tp::AttitudeTelemetry> copy() {
    std::lock_guard lock(m);
    return samples;
  }
  std::unique_ptr<tp::Participant> participant;
  std::optional<tp::Reader<tp::AttitudeTelemetry>> reader;
  std::mutex m;
  std::vector<tp::AttitudeTelemetry> samples;
};

// Until the monitor has discovered the planner and the sim. Profiles are keep-last 1 per spacecraft, so a monitor
// that matches the planner only after two profiles of one spacecraft were written receives the newer alone, and
// waits for the other's verdict until its timeout (Fast DDS discovery can take a second's announcement period).
bool monitor_sees_planner_and_sim(const Process& monitor) {
  return wait_for_text(monitor, "planner/planner-1 seen", 30s, false) &&
         wait_for_text(monitor, "sim/sim-1 seen", 30s, false);
}

// 1. A stale request is rejected stale_epoch, one too far ahead bad_epoch, a near-future one planned at its epoch.
void stale_epoch_rejected(const std::string& test, int domain, const std::string& backend) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on(backend));
  const double now = unix_now_s();
  int code = -1;
  const auto a = request(dir, "request", domain, backend,
                         {"--json", paper("near", now + 30.0).dump(), "--json", paper("stale", now - 5.0).dump(),
                          "--json", paper("far", now + 2 * 86400.0).dump(), "--timeout", "30"},
                         &code);
  EXPECT_EQ(code, 1);  // documented: 1 when any answer is rejected
  ASSERT_EQ(a.size(), 3U);
  EXPECT_EQ(a[0]["status"], "ok") << a[0].dump();
  EXPECT_DOUBLE_EQ(a[0]["profile"]["epoch_s"].get<double>(), now + 30.0);  // the epoch asked for, unchanged
  EXPECT_EQ(a[1]["status"], "rejected");
  EXPECT_EQ(a[1]["error"]["code"], "stale_epoch") << a[1].dump();
  EXPECT_EQ(a[1]["profile"], nullptr);
  EXPECT_EQ(a[2]["status"], "rejected");
  EXPECT_EQ(a[2]["error"]["code"], "bad_epoch") << a[2].dump();
  for (const auto& x : a) EXPECT_EQ(x["statuses_received"], 1) << x.dump();  // accepted is not an answer
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  std::printf("stale request rejected: %s\n", a[1]["error"]["message"].get<std::string>().c_str());
}

TEST_F(Operations, StaleEpochRejectedFastdds) {
  stale_epoch_rejected("StaleEpochRejectedFastdds", 109, "fastdds");
}
TEST_F(Operations, StaleEpochRejectedCyclonedds) {
  stale_epoch_rejected("StaleEpochRejectedCyclonedds", 110, "cyclonedds");
}

// 2. epoch_s = 0: planned at the planner's answer time + its lead (2 s here).
void asap_epoch(const std::string& test, int domain, const std::string& backend) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--epoch-lead", "2"}), dir, on(backend));
  const double before = unix_now_s();
  const auto a = request(dir, "request", domain, backend, {"--json", paper("asap", 0.0).dump(), "--timeout", "30"});
  const double after = unix_now_s();
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  const double epoch = a[0]["profile"]["epoch_s"].get<double>();
  EXPECT_GE(epoch, before + 2.0);
  EXPECT_LE(epoch, after + 2.0);
  // The status arrived `latency_ms` after the first send, which is after `before`: the answer time is bracketed.
  EXPECT_LT(after - before, 30.0);
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  std::printf("epoch_s = 0 planned at %.3f s = request start + %.3f s (lead 2 s; request took %.3f s)\n", epoch,
              epoch - before, after - before);
}

TEST_F(Operations, AsapEpochPlannedAtNowPlusLeadFastdds) {
  asap_epoch("AsapEpochPlannedAtNowPlusLeadFastdds", 111, "fastdds");
}
TEST_F(Operations, AsapEpochPlannedAtNowPlusLeadCyclonedds) {
  asap_epoch("AsapEpochPlannedAtNowPlusLeadCyclonedds", 112, "cyclonedds");
}

// 3. A manoeuvre cancelled before its epoch is never flown; one aborted mid-flight stops, the spacecraft holds, the
// planner marks both cancelled and the monitor's verdicts say so. Sim at 2x real time (the abort, a fresh DDS
// participant, must reach the sim within the remaining 22 s of wall time on a loaded machine); the planner on its
// clock.
void cancel_and_abort(const std::string& test, int domain, const std::string& backend) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--use-sim-time"}), dir, on(backend));
  Process sim("sim", bin("poinsot-sim"), with_domain(domain, {"--time-mode", "scaled", "--time-scale", "2"}), dir,
              on(backend));
  Process monitor("monitor", bin("poinsot-monitor"),
                  with_domain(domain, {"--exit-after", "2", "--timeout", "120", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001"}),
                  dir, on(backend));
  ASSERT_TRUE(monitor_sees_planner_and_sim(monitor)) << monitor.stderr_text();
  // The sim's clock is UNIX time while idle (it starts there): 20 s ahead is still in the future when cancelled.
  const double later = unix_now_s() + 20.0;
  auto a = request(dir, "request-later", domain, backend, {"--json", paper("later", later).dump()});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  a = request(dir, "cancel", domain, backend, {"--cancel", "later", "--timeout", "20"});
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0]["status"], "cancelled") << a[0].dump();
  EXPECT_EQ(a[0]["error"]["code"], "cancelled");

  a = request(dir, "request-flown", domain, backend, {"--json", paper("flown", 0.0).dump()});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  const double epoch = a[0]["profile"]["epoch_s"].get<double>();
  // A quarter in (the monitor's 25 % progress line: 15 s of 60, 7.5 s wall), abort.
  ASSERT_TRUE(wait_for_count(monitor, "flown flying: t =", 2, 60s)) << monitor.stdout_text() << sim.stderr_text();
  a = request(dir, "abort", domain, backend, {"--abort"});
  ASSERT_EQ(a.size(), 1U);
  EXPECT_EQ(a[0]["status"], "sent");

  const auto mon_exit = monitor.wait(90s);
  ASSERT_TRUE(mon_exit && mon_exit->exited) << monitor.stdout_text();
  EXPECT_EQ(mon_exit->code, 0) << monitor.stdout_text();
  const ExitStatus si = sim.terminate();
  EXPECT_TRUE(si.exited && si.code == 0) << sim.stderr_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);

  // The sim never flew "later" and stopped "flown" between 25 % and its end, holding.
  EXPECT_EQ(sim.stderr_text().find("flying later"), std::string::npos) << sim.stderr_text();
  EXPECT_NE(sim.stderr_text().find("cancel later: dropped from the queue"), std::string::npos) << sim.stderr_text();
  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim.stdout_text();
  const json& r = reports[0];
  EXPECT_EQ(r["request_id"], "flown");
  EXPECT_EQ(r["stopped_by"], "abort");
  const double t_stop = r["t_end_s"].get<double>();
  EXPECT_GT(t_stop, epoch + 14.0);
  EXPECT_LT(t_stop, epoch + 60.0);
  EXPECT_NEAR(r["steps"].get<double>(), (t_stop - epoch) * 100.0, 1.0);  // 100 Hz from the epoch
  // The planner marked "flown" cancelled (aborted); the monitor saw it change.
  EXPECT_NE(monitor.stdout_text().find("flown: now cancelled by the planner: aborted"), std::string::npos)
      << monitor.stdout_text();

  const json ms = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(ms.is_discarded());
  ASSERT_EQ(ms["verdicts"].size(), 2U) << ms.dump();
  const json* later_v = nullptr;
  const json* flown_v = nullptr;
  for (const json& v : ms["verdicts"]) (v["request_id"] == "later" ? later_v : flown_v) = &v;
  ASSERT_TRUE(later_v && flown_v) << ms.dump();
  EXPECT_TRUE((*later_v)["pass"].get<bool>()) << later_v->dump();
  EXPECT_EQ((*later_v)["outcome"], "cancelled");
  EXPECT_FALSE((*later_v)["flown"].get<bool>());
  EXPECT_TRUE((*flown_v)["pass"].get<bool>()) << flown_v->dump();
  EXPECT_EQ((*flown_v)["outcome"], "aborted");
  EXPECT_TRUE((*flown_v)["flown"].get<bool>());
  EXPECT_GE((*flown_v)["hold_samples"].get<int>(), 5);
  EXPECT_LE((*flown_v)["hold_drift_rad"].get<double>(), 1e-9);
  EXPECT_EQ((*flown_v)["hold_rate_rad_s"].get<double>(), 0.0);
  EXPECT_EQ((*flown_v)["hold_eps_rad_s2"].get<double>(), 0.0);
  EXPECT_GE((*flown_v)["stopped_at_s"].get<double>(), t_stop - 1e-6);
  EXPECT_LT((*flown_v)["peak_tracking_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR((*flown_v)["hold_q"][k].get<double>(), r["hold_q"][k].get<double>(), 1e-9);
  }
  EXPECT_GE(ms["counts"]["commands"].get<int>(), 2);
  std::printf("aborted at t = epoch + %.3f s after %d steps; held for %d samples, drift %.3g rad\n", t_stop - epoch,
              r["steps"].get<int>(), (*flown_v)["hold_samples"].get<int>(), (*flown_v)["hold_drift_rad"].get<double>());
}

TEST_F(Operations, CancelBeforeFlightAndAbortMidFlightFastdds) {
  cancel_and_abort("CancelBeforeFlightAndAbortMidFlightFastdds", 113, "fastdds");
}
TEST_F(Operations, CancelBeforeFlightAndAbortMidFlightCyclonedds) {
  cancel_and_abort("CancelBeforeFlightAndAbortMidFlightCyclonedds", 114, "cyclonedds");
}

// 4. Two manoeuvres sequenced back to back (the second's epoch = the first's end), flown at 10x real time with
// the planner on the sim's clock: both meet their end states, the second starts exactly where the first ended,
// and telemetry time never goes back.
void back_to_back(const std::string& test, int domain, const std::string& backend) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--use-sim-time"}), dir, on(backend));
  Process sim("sim", bin("poinsot-sim"),
              with_domain(domain, {"--time-mode", "scaled", "--time-scale", "10", "--exit-after", "2"}), dir,
              on(backend));
  Process monitor("monitor", bin("poinsot-monitor"),
                  with_domain(domain, {"--exit-after", "2", "--timeout", "120", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001"}),
                  dir, on(backend));
  TelemetryLog log(domain, backend == "fastdds" ? tp::Backend::fastdds : tp::Backend::cyclonedds);
  ASSERT_TRUE(monitor_sees_planner_and_sim(monitor)) << monitor.stderr_text();
  auto a = request(dir, "request-1", domain, backend, {"--json", paper("first", 0.0).dump()});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  const double epoch1 = a[0]["profile"]["epoch_s"].get<double>();
  a = request(dir, "request-2", domain, backend, {"--json", paper("second", epoch1 + 60.0, true).dump()});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  EXPECT_DOUBLE_EQ(a[0]["profile"]["epoch_s"].get<double>(), epoch1 + 60.0);

  const auto sim_exit = sim.wait(90s);
  ASSERT_TRUE(sim_exit && sim_exit->exited) << sim.stderr_text();
  EXPECT_EQ(sim_exit->code, 0);
  const auto mon_exit = monitor.wait(60s);
  ASSERT_TRUE(mon_exit && mon_exit->exited) << monitor.stdout_text();
  EXPECT_EQ(mon_exit->code, 0) << monitor.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);

  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 2U) << sim.stdout_text();
  EXPECT_EQ(reports[0]["request_id"], "first");
  EXPECT_EQ(reports[1]["request_id"], "second");
  EXPECT_NEAR(reports[0]["t_end_s"].get<double>(), epoch1 + 60.0, 1e-6);
  EXPECT_NEAR(reports[1]["t_end_s"].get<double>(), epoch1 + 120.0, 1e-6);
  for (const json& r : reports) {
    EXPECT_EQ(r["steps"].get<int>(), 6000) << r.dump();  // each whole, from its epoch
    EXPECT_LT(r["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec) << r.dump();
    EXPECT_LT(r["terminal_rate_error_rad_s"].get<double>(), 1e-9) << r.dump();
  }
  const json ms = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(ms.is_discarded());
  ASSERT_EQ(ms["verdicts"].size(), 2U) << ms.dump();
  for (const json& v : ms["verdicts"]) {
    EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
    EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  }

  // Telemetry: monotonic in time, "first" up to epoch1 + 60, "second" from there.
  const auto tm = log.copy();
  ASSERT_GT(tm.size(), 1000U);  // 2 x 601 at 10 Hz, best effort
  std::size_t backwards = 0, n_first = 0, n_second = 0;
  double first_second_t = 1e300, last_first_t = -1e300;
  for (std::size_t i = 1; i < tm.size(); ++i) backwards += tm[i].t_s < tm[i - 1].t_s ? 1 : 0;
  for (const auto& t : tm) {
    if (t.request_id == "first") {
      ++n_first;
      last_first_t = std::max(last_first_t, t.t_s);
    }
    if (t.request_id == "second") {
      ++n_second;
      first_second_t = std::min(first_second_t, t.t_s);
    }
  }
  EXPECT_EQ(backwards, 0U);
  EXPECT_GT(n_first, 500U);
  EXPECT_GT(n_second, 500U);
  EXPECT_NEAR(last_first_t, epoch1 + 60.0, 1e-6);
  EXPECT_NEAR(first_second_t, epoch1 + 60.0, 1e-6);
  std::printf("back to back: %zu telemetry samples, none backwards; first ends and second starts at epoch1 + %.6f s\n",
              tm.size(), first_second_t - epoch1);
}

TEST_F(Operations, SequencedManoeuvresBackToBackFastdds) {
  back_to_back("SequencedManoeuvresBackToBackFastdds", 115, "fastdds");
}
TEST_F(Operations, SequencedManoeuvresBackToBackCyclonedds) {
  back_to_back("SequencedManoeuvresBackToBackCyclonedds", 116, "cyclonedds");
}

// 5. Re-planning mid-manoeuvre: `poinsot request --from-telemetry` while the paper case is flown takes the latest
// telemetry state, propagates it along the current profile to telemetry time + 10 s, and plans from there to a new
// target; the sim takes over at that epoch from its own state, and the new manoeuvre meets its end state (open loop:
// only if the planned initial state is where the spacecraft really was). Vendors mixed (planner and requester on
// Fast DDS, sim and monitor on Cyclone DDS).
TEST_F(Operations, ReplanFromTelemetryMidManoeuvre) {
  const std::string dir = test_dir("ReplanFromTelemetryMidManoeuvre");
  const int domain = 117;
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--use-sim-time"}), dir, on("fastdds"));
  Process sim("sim", bin("poinsot-sim"),
              with_domain(domain, {"--time-mode", "scaled", "--time-scale", "5", "--exit-after", "1"}), dir,
              on("cyclonedds"));
  Process monitor("monitor", bin("poinsot-monitor"),
                  with_domain(domain, {"--exit-after", "1", "--timeout", "120", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001"}),
                  dir, on("cyclonedds"));
  ASSERT_TRUE(monitor_sees_planner_and_sim(monitor)) << monitor.stderr_text();
  auto a = request(dir, "request-1", domain, "fastdds", {"--json", paper("first", 0.0).dump()});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  const double epoch1 = a[0]["profile"]["epoch_s"].get<double>();
  ASSERT_TRUE(wait_for_count(monitor, "first flying: t =", 2, 60s)) << monitor.stdout_text() << sim.stderr_text();
  // To the paper's initial attitude, at rest, in 60 s, from wherever the spacecraft will be 10 s from now.
  json target = paper("replan", 0.0, true);
  target["wT_rad_s"] = {0.0, 0.0, 0.0};
  a = request(dir, "request-2", domain, "fastdds",
              {"--from-telemetry", "--lead", "10", "--json", target.dump(), "--timeout", "30"});
  ASSERT_EQ(a.size(), 1U);
  ASSERT_EQ(a[0]["status"], "ok") << a[0].dump();
  const double epoch2 = a[0]["profile"]["epoch_s"].get<double>();
  EXPECT_GT(epoch2, epoch1 + 15.0);  // mid-manoeuvre: after the 25 % mark
  EXPECT_LT(epoch2, epoch1 + 60.0);

  const auto sim_exit = sim.wait(90s);
  ASSERT_TRUE(sim_exit && sim_exit->exited) << sim.stderr_text();
  const auto mon_exit = monitor.wait(60s);
  ASSERT_TRUE(mon_exit && mon_exit->exited) << monitor.stdout_text();
  EXPECT_EQ(mon_exit->code, 0) << monitor.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);

  EXPECT_NE(sim.stderr_text().find("profile replan replaces first"), std::string::npos) << sim.stderr_text();
  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim.stdout_text();
  EXPECT_EQ(reports[0]["request_id"], "replan");
  EXPECT_EQ(reports[0]["steps"].get<int>(), 6000);
  EXPECT_NEAR(reports[0]["t_end_s"].get<double>(), epoch2 + 60.0, 1e-6);
  EXPECT_LT(reports[0]["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec) << reports[0].dump();
  EXPECT_LT(reports[0]["terminal_rate_error_rad_s"].get<double>(), 1e-9);
  const json ms = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(ms.is_discarded());
  ASSERT_EQ(ms["verdicts"].size(), 1U) << ms.dump();
  const json& v = ms["verdicts"][0];
  EXPECT_EQ(v["request_id"], "replan");
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  EXPECT_LT(v["peak_tracking_error_arcsec"].get<double>(), kTerminalBoundArcsec) << v.dump();
  std::printf("re-planned at epoch1 + %.3f s from telemetry: terminal error %.3g arcsec, peak tracking %.3g arcsec\n",
              epoch2 - epoch1, reports[0]["terminal_attitude_error_arcsec"].get<double>(),
              v["peak_tracking_error_arcsec"].get<double>());
}

}  // namespace
}  // namespace poinsot::itest
