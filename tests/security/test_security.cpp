// DDS Security end to end: the real planner, sim, monitor and `poinsot request` with the test PKI of
// scripts/make-test-pki.sh (made by the ctest fixture security.pki), each vendor on its own, each test on its own
// domain, all with the project's loopback-only configuration.
//
// What "gets nothing" means here: an eavesdropper (security_probe) subscribed to every topic counts zero samples
// while an authorised request is answered on the same bus in the same window (the positive control shows that
// there was something to see), and a request from the wrong identity is never answered (the planner's log shows
// one answered request: the authorised one).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "dds_test.hpp"
#include "process.hpp"

namespace poinsot::itest {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

constexpr double kTerminalBoundArcsec = 1e-3;
const std::string kPki = POINSOT_TEST_PKI;
const std::string kForeign = kPki + "/foreign";
const std::string kPaperRequest =
    R"({"id":"paper-6.6-6.7","q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],)"
    R"("w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],)"
    R"("qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],)"
    R"("wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"auto"})";

std::vector<std::string> args(int domain, std::vector<std::string> a, const std::string& dir = {},
                              const std::string& identity = {}) {
  a.insert(a.end(), {"--domain", std::to_string(domain)});
  if (!dir.empty()) a.insert(a.end(), {"--security-dir", dir});
  if (!identity.empty()) a.insert(a.end(), {"--security-identity", identity});
  return a;
}
json last_json(const std::string& text) {
  auto all = json_lines(text);
  return all.empty() ? json::object() : all.back();
}
// Requests the planner answered, from its shutdown line ("shutdown: received R, answered A (...", planner.cpp): -1
// when it has none (it did not shut down cleanly).
int answered(const std::string& planner_log) {
  static const std::regex shutdown_line(R"(shutdown: received \d+, answered (\d+) \()");
  std::smatch m;
  return std::regex_search(planner_log, m, shutdown_line) ? std::stoi(m[1]) : -1;
}
// Samples from the secured system. Requests are left out: the outsider's own requester is on the outsider's side
// of the fence (plain DDS, or the same foreign CA), so the eavesdropper legitimately hears those.
int sum_counts(const json& probe) {
  int n = 0;
  for (const char* t : {"maneuver_status", "reference_profile", "attitude_telemetry", "heartbeat"}) {
    n += probe.value(t, 0);
  }
  return n;
}

struct Vendor {
  std::string backend;
  int first_domain;
};
const Vendor kFast{"fastdds", 201};
const Vendor kCyclone{"cyclonedds", 211};

class Security : public DdsTest {};

// --- The demo manoeuvre with every component authenticated ------------------------------------------------------

void flight_secure(const std::string& test, const Vendor& v) {
  const int domain = v.first_domain;
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), args(domain, {}, kPki), dir, on(v.backend));
  // Scaled time (3 s of flight), not afap: secure matching takes longer than plain, and an afap flight (0.25 s)
  // can be over before the monitor's best-effort telemetry reader has matched the sim's writer.
  Process sim("sim", bin("poinsot-sim"),
              args(domain, {"--time-mode", "scaled", "--time-scale", "20", "--exit-after", "1"}, kPki), dir,
              on(v.backend));
  Process monitor("monitor", bin("poinsot-monitor"),
                  args(domain,
                       {"--exit-after", "1", "--timeout", "90", "--output-dir", dir, "--summary",
                        dir + "/monitor-summary.json", "--bound", "0.001"},
                       kPki),
                  dir, on(v.backend));
  Process probe("probe", POINSOT_PROBE, args(domain, {"--transport", v.backend, "--seconds", "8"}, kPki, "monitor"),
                dir);
  std::this_thread::sleep_for(3s);  // sim and monitor handshakes done before the profile flies
  Process request("request", bin("poinsot"),
                  args(domain, {"request", "--json", kPaperRequest, "--timeout", "45"}, kPki), dir, on(v.backend));
  const auto req_exit = request.wait(90s);
  EXPECT_TRUE(req_exit && req_exit->exited && req_exit->code == 0) << request.stderr_text();
  const json answer = last_json(request.stdout_text());
  EXPECT_EQ(answer.value("status", ""), "ok") << request.stdout_text() << request.stderr_text();

  const auto sim_exit = sim.wait(90s);
  EXPECT_TRUE(sim_exit && sim_exit->exited && sim_exit->code == 0) << sim.stderr_text();
  const json report = last_json(sim.stdout_text());
  EXPECT_EQ(report.value("request_id", ""), "paper-6.6-6.7") << sim.stderr_text();
  EXPECT_LT(report.value("terminal_attitude_error_arcsec", 1e9), kTerminalBoundArcsec) << report.dump();

  const auto mon_exit = monitor.wait(90s);
  EXPECT_TRUE(mon_exit && mon_exit->exited && mon_exit->code == 0) << monitor.stderr_text();
  const json summary = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(summary.is_discarded());
  ASSERT_EQ(summary["verdicts"].size(), 1U) << summary.dump();
  const json& verdict = summary["verdicts"][0];
  EXPECT_TRUE(verdict["pass"].get<bool>()) << verdict.dump();
  EXPECT_LT(verdict["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_TRUE(std::regex_search(monitor.stdout_text(), std::regex("terminal attitude error: .* arcsec")))
      << monitor.stdout_text();

  const auto probe_exit = probe.wait(30s);
  ASSERT_TRUE(probe_exit && probe_exit->exited && probe_exit->code == 0) << probe.stderr_text();
  EXPECT_GT(last_json(probe.stdout_text()).value("secure_heartbeats", 0), 0) << probe.stdout_text();

  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  for (const Process* p : {&planner, &sim, &monitor}) {
    EXPECT_NE(p->stderr_text().find("DDS Security: on"), std::string::npos) << p->name() << ": " << p->stderr_text();
  }
  std::printf("secure flight (%s): terminal attitude error %.3g arcsec (monitor %.3g)\n", v.backend.c_str(),
              report.value("terminal_attitude_error_arcsec", -1.0),
              verdict["terminal_attitude_error_arcsec"].get<double>());
}

TEST_F(Security, FlightSecureFastDds) {
  flight_secure("FlightSecureFastDds", kFast);
}
TEST_F(Security, FlightSecureCyclone) {
  flight_secure("FlightSecureCyclone", kCyclone);
}

// --- Outsiders: no credentials, or credentials from another CA ----------------------------------------------------

// A secure planner; an outsider eavesdrops on every topic and sends the paper request; then an authorised request
// is answered while the outsider still listens. `outsider_dir` empty = plain DDS.
void outsider_gets_nothing(const std::string& test, int domain, const std::string& backend,
                           const std::string& outsider_dir) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), args(domain, {}, kPki), dir, on(backend));
  Process eavesdropper(
      "eavesdropper", POINSOT_PROBE,
      args(domain, {"--transport", backend, "--seconds", "14"}, outsider_dir, outsider_dir.empty() ? "" : "monitor"),
      dir);
  Process control("control", POINSOT_PROBE, args(domain, {"--transport", backend, "--seconds", "14"}, kPki, "monitor"),
                  dir);
  {
    Process outsider("outsider", bin("poinsot"),
                     args(domain, {"request", "--json", kPaperRequest, "--timeout", "6", "--wait-planner", "3"},
                          outsider_dir, outsider_dir.empty() ? "" : "request"),
                     dir, on(backend));
    const auto e = outsider.wait(30s);
    ASSERT_TRUE(e && e->exited) << outsider.stderr_text();
    EXPECT_EQ(e->code, 3) << "expected exit 3 (timeouts)\n" << outsider.stderr_text();
    const json a = last_json(outsider.stdout_text());
    EXPECT_EQ(a.value("status", ""), "timeout") << outsider.stdout_text() << outsider.stderr_text();
    EXPECT_FALSE(a.contains("profile")) << a.dump();
  }
  {
    Process insider("insider", bin("poinsot"),
                    args(domain, {"request", "--json", kPaperRequest, "--timeout", "20"}, kPki), dir, on(backend));
    const auto e = insider.wait(40s);
    ASSERT_TRUE(e && e->exited && e->code == 0) << insider.stderr_text();
    EXPECT_EQ(last_json(insider.stdout_text()).value("status", ""), "ok") << insider.stdout_text();
  }
  const auto ee = eavesdropper.wait(40s);
  const auto ce = control.wait(40s);
  ASSERT_TRUE(ee && ee->exited && ee->code == 0) << eavesdropper.stderr_text();
  ASSERT_TRUE(ce && ce->exited && ce->code == 0) << control.stderr_text();
  const json seen = last_json(eavesdropper.stdout_text());
  const json control_seen = last_json(control.stdout_text());
  EXPECT_EQ(sum_counts(seen), 0) << "outsider saw " << seen.dump();
  EXPECT_GE(control_seen.value("reference_profile", 0), 1) << "authorised reader saw " << control_seen.dump();
  EXPECT_GE(control_seen.value("maneuver_status", 0), 1) << control_seen.dump();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  EXPECT_EQ(answered(planner.stderr_text()), 1) << planner.stderr_text();
}

TEST_F(Security, NoCredentialsGetNothingFastDds) {
  outsider_gets_nothing("NoCredentialsGetNothingFastDds", kFast.first_domain + 1, kFast.backend, "");
}
TEST_F(Security, NoCredentialsGetNothingCyclone) {
  outsider_gets_nothing("NoCredentialsGetNothingCyclone", kCyclone.first_domain + 1, kCyclone.backend, "");
}
TEST_F(Security, ForeignCaGetsNothingFastDds) {
  outsider_gets_nothing("ForeignCaGetsNothingFastDds", kFast.first_domain + 2, kFast.backend, kForeign);
}
TEST_F(Security, ForeignCaGetsNothingCyclone) {
  outsider_gets_nothing("ForeignCaGetsNothingCyclone", kCyclone.first_domain + 2, kCyclone.backend, kForeign);
}

// --- An authenticated identity without a publish grant on requests --------------------------------------------

void no_write_grant(const std::string& test, int domain, const std::string& backend) {
  const std::string dir = test_dir(test);
  Process planner("planner", bin("poinsot-planner"), args(domain, {}, kPki), dir, on(backend));
  {
    Process intruder(
        "intruder", bin("poinsot"),
        args(domain, {"request", "--json", kPaperRequest, "--timeout", "6", "--wait-planner", "3"}, kPki, "intruder"),
        dir, on(backend));
    const auto e = intruder.wait(30s);
    ASSERT_TRUE(e && e->exited) << intruder.stderr_text();
    // Access control refuses the request writer locally, so the tool fails before sending; if a vendor let the
    // writer through, the planner's side would still refuse it and the request would time out.
    EXPECT_NE(e->code, 0) << intruder.stdout_text() << intruder.stderr_text();
    EXPECT_NE(last_json(intruder.stdout_text()).value("status", ""), "ok") << intruder.stdout_text();
  }
  {
    Process insider("insider", bin("poinsot"),
                    args(domain, {"request", "--json", kPaperRequest, "--timeout", "20"}, kPki), dir, on(backend));
    const auto e = insider.wait(40s);
    ASSERT_TRUE(e && e->exited && e->code == 0) << insider.stderr_text();
  }
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  EXPECT_EQ(answered(planner.stderr_text()), 1) << planner.stderr_text();
}

TEST_F(Security, NoWriteGrantCannotRequestFastDds) {
  no_write_grant("NoWriteGrantCannotRequestFastDds", kFast.first_domain + 3, kFast.backend);
}
TEST_F(Security, NoWriteGrantCannotRequestCyclone) {
  no_write_grant("NoWriteGrantCannotRequestCyclone", kCyclone.first_domain + 3, kCyclone.backend);
}

// --- Is a refused participant visible in the refusing side's logs? ---------------------------------------------

// A foreign-CA requester against a secure planner. Cyclone logs the failed handshake ("... handshake ... failed:
// Certificate not valid ...") at its default warning verbosity on whichever side validates the other's certificate
// during the reply; which side that is depends on the participants' GUIDs, so both logs are searched. A participant
// without any credentials is ignored without a word by both vendors (there is no handshake to fail).
TEST_F(Security, RefusalLoggedCyclone) {
  const int domain = kCyclone.first_domain + 4;
  const std::string dir = test_dir("RefusalLoggedCyclone");
  Process planner("planner", bin("poinsot-planner"), args(domain, {}, kPki), dir, on(kCyclone.backend));
  Process outsider(
      "outsider", bin("poinsot"),
      args(domain, {"request", "--json", kPaperRequest, "--timeout", "6", "--wait-planner", "3"}, kForeign, "request"),
      dir, on(kCyclone.backend));
  const auto e = outsider.wait(30s);
  ASSERT_TRUE(e && e->exited) << outsider.stderr_text();
  EXPECT_EQ(last_json(outsider.stdout_text()).value("status", ""), "timeout") << outsider.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  const std::regex refused("handshake.*failed.*Certificate not valid", std::regex::icase);
  const bool in_planner = std::regex_search(planner.stderr_text(), refused);
  const bool in_outsider = std::regex_search(outsider.stderr_text(), refused);
  EXPECT_TRUE(in_planner || in_outsider) << "planner:\n"
                                         << planner.stderr_text() << "\noutsider:\n"
                                         << outsider.stderr_text();
  std::printf("refused handshake logged by: %s%s\n", in_planner ? "planner " : "", in_outsider ? "outsider" : "");
  EXPECT_EQ(answered(planner.stderr_text()), 0) << planner.stderr_text();
}

// Fast DDS 2.9 says nothing about a refused handshake, at any verbosity this build has, and its security logging
// plugin (dds.sec.log.builtin.DDS_LogTopic at DEBUG_LEVEL, --security-log) writes nothing for it either. This test
// pins that claim of docs/security.md: when it fails, Fast DDS has started to log refusals - update the docs.
TEST_F(Security, RefusalSilentFastDds) {
  const int domain = kFast.first_domain + 4;
  const std::string dir = test_dir("RefusalSilentFastDds");
  const std::string sec_log = dir + "/planner-security.log";
  Process planner("planner", bin("poinsot-planner"), args(domain, {"--security-log", sec_log}, kPki), dir,
                  on(kFast.backend));
  Process outsider(
      "outsider", bin("poinsot"),
      args(domain, {"request", "--json", kPaperRequest, "--timeout", "6", "--wait-planner", "3"}, kForeign, "request"),
      dir, on(kFast.backend));
  const auto e = outsider.wait(30s);
  ASSERT_TRUE(e && e->exited) << outsider.stderr_text();
  EXPECT_EQ(last_json(outsider.stdout_text()).value("status", ""), "timeout") << outsider.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  EXPECT_EQ(answered(planner.stderr_text()), 0) << planner.stderr_text();
  const std::regex any_mention("handshake|authenticat|certificate", std::regex::icase);
  EXPECT_FALSE(std::regex_search(planner.stderr_text() + planner.stdout_text() + read_file(sec_log), any_mention))
      << "Fast DDS logged the refusal - docs/security.md says it does not:\n"
      << planner.stderr_text() << planner.stdout_text() << read_file(sec_log);
}

// --- Mixed vendors with security: not supported ---------------------------------------------------------------

// Fast DDS 2.9 and Cyclone 0.10 fail the secure handshake when the Fast side initiates it. Measured here: a Fast
// planner never answered a Cyclone requester (0 of 3 runs), while a Cyclone planner answered a Fast requester in 2 of
// 3 runs - so a mixed secure system is worse than broken, it is unpredictable. This test pins the reproducible half.
TEST_F(Security, MixedVendorSecureNotSupported) {
  const int domain = 221;
  const std::string dir = test_dir("MixedVendorSecureNotSupported");
  Process planner("planner", bin("poinsot-planner"), args(domain, {}, kPki), dir, on(kFast.backend));
  Process request("request", bin("poinsot"),
                  args(domain, {"request", "--json", kPaperRequest, "--timeout", "8", "--wait-planner", "4"}, kPki),
                  dir, on(kCyclone.backend));
  const auto e = request.wait(30s);
  ASSERT_TRUE(e && e->exited) << request.stderr_text();
  EXPECT_EQ(last_json(request.stdout_text()).value("status", ""), "timeout") << request.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  EXPECT_EQ(answered(planner.stderr_text()), 0) << planner.stderr_text();
}

}  // namespace
}  // namespace poinsot::itest
