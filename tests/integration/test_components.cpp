// Multi-process tests of planner, sim, monitor and `poinsot request`: real executables on localhost, each test
// on its own DDS domain (so ctest -j runs them in parallel), all with the project's loopback-only configuration
// (the transport loads config/*.xml; nothing here overrides it).
//
// Expected numbers and where they come from:
//  - J·T³ of the paper's manoeuvre (6.6)–(6.7): 0.47813, the true optimum (NOTES.md §2), which auto picks over the
//    closed form's 0.4797 (paper §9, "modified" J).
//  - Terminal attitude error bound 1e-3 arcsec: the planner verifies every profile to 1e-9 (dimensionless boundary
//    residual, i.e. ~2e-4 arcsec), and RK4 at 100 Hz over 60 s adds O(h⁴) ≈ 1e-8 relative; measured ~7e-9 arcsec.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <fstream>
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

constexpr double kPaperJnd = 0.47813;
constexpr double kTerminalBoundArcsec = 1e-3;
const std::string kPaperRequest =
    R"({"id":"paper-6.6-6.7","q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],)"
    R"("w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],)"
    R"("qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],)"
    R"("wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"auto"})";

class Components : public DdsTest {};

// NOLINTNEXTLINE(bugprone-exception-escape): clang-tidy 14 misreads nlohmann::json's noexcept special members
struct FlightResult {
  json request_answer, sim_report, monitor_summary;
};

// planner, sim (as fast as possible), monitor and requester, each on its own vendor: request → status → profile →
// flown → judged.
FlightResult fly_paper_case(const std::string& test, int domain, const std::string& planner_backend,
                            const std::string& sim_backend, const std::string& monitor_backend,
                            const std::string& request_backend) {
  const std::string dir = test_dir(test);
  FlightResult r;
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on(planner_backend));
  Process sim("sim", bin("poinsot-sim"), with_domain(domain, {"--time-mode", "afap", "--exit-after", "1"}), dir,
              on(sim_backend));
  Process monitor("monitor", bin("poinsot-monitor"),
                  with_domain(domain, {"--exit-after", "1", "--timeout", "60", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001"}),
                  dir, on(monitor_backend));
  Process request("request", bin("poinsot"),
                  with_domain(domain, {"request", "--json", kPaperRequest, "--timeout", "30"}), dir,
                  on(request_backend));
  const auto req_exit = request.wait(60s);
  EXPECT_TRUE(req_exit && req_exit->exited && req_exit->code == 0) << request.stderr_text();
  const auto answers = json_lines(request.stdout_text());
  EXPECT_EQ(answers.size(), 1U) << request.stdout_text();
  if (!answers.empty()) r.request_answer = answers[0];

  const auto sim_exit = sim.wait(60s);
  EXPECT_TRUE(sim_exit && sim_exit->exited && sim_exit->code == 0) << sim.stderr_text();
  const auto reports = json_lines(sim.stdout_text());
  EXPECT_EQ(reports.size(), 1U) << sim.stderr_text();
  if (!reports.empty()) r.sim_report = reports[0];

  const auto mon_exit = monitor.wait(60s);
  EXPECT_TRUE(mon_exit && mon_exit->exited && mon_exit->code == 0) << monitor.stdout_text() << monitor.stderr_text();
  r.monitor_summary = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);

  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << "planner did not exit cleanly on SIGTERM: " << pl.code;
  return r;
}

void expect_paper_flight(const FlightResult& r) {
  EXPECT_EQ(r.request_answer.value("status", ""), "ok") << r.request_answer.dump();
  ASSERT_TRUE(r.request_answer.contains("profile") && r.request_answer["profile"].is_object())
      << r.request_answer.dump();
  EXPECT_NEAR(r.request_answer["profile"]["J_nd"].get<double>(), kPaperJnd, 5e-6);
  EXPECT_EQ(r.sim_report.value("request_id", ""), "paper-6.6-6.7");
  EXPECT_LT(r.sim_report.value("terminal_attitude_error_arcsec", 1e9), kTerminalBoundArcsec) << r.sim_report.dump();
  EXPECT_LT(r.sim_report.value("terminal_rate_error_rad_s", 1e9), 1e-9);
  ASSERT_FALSE(r.monitor_summary.is_discarded());
  ASSERT_EQ(r.monitor_summary["verdicts"].size(), 1U) << r.monitor_summary.dump();
  const json& v = r.monitor_summary["verdicts"][0];
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_LT(v["reference_mismatch_rad"].get<double>(), 1e-9);  // sim and monitor evaluate the same law
  EXPECT_GE(v["telemetry_samples"].get<int>(), 500);           // 601 sent at 10 Hz over 60 s, best effort
  EXPECT_EQ(r.monitor_summary["counts"]["missing_status"].get<int>(), 0);
  EXPECT_EQ(r.monitor_summary["counts"]["incompatible_qos"].get<int>(), 0);
  std::printf("terminal attitude error: sim %.3g arcsec, monitor %.3g arcsec; status latency %.2f ms; %d samples\n",
              r.sim_report.value("terminal_attitude_error_arcsec", -1.0),
              v["terminal_attitude_error_arcsec"].get<double>(), r.request_answer.value("latency_ms", -1.0),
              v["telemetry_samples"].get<int>());
}

TEST_F(Components, FlightAllFastDds) {
  expect_paper_flight(fly_paper_case("FlightAllFastDds", 181, "fastdds", "fastdds", "fastdds", "fastdds"));
}
TEST_F(Components, FlightAllCyclone) {
  expect_paper_flight(fly_paper_case("FlightAllCyclone", 182, "cyclonedds", "cyclonedds", "cyclonedds", "cyclonedds"));
}
TEST_F(Components, FlightFastPlannerCycloneSimMonitor) {
  expect_paper_flight(
      fly_paper_case("FlightFastPlannerCycloneSimMonitor", 183, "fastdds", "cyclonedds", "cyclonedds", "cyclonedds"));
}
TEST_F(Components, FlightCyclonePlannerFastSimMonitor) {
  expect_paper_flight(
      fly_paper_case("FlightCyclonePlannerFastSimMonitor", 184, "cyclonedds", "fastdds", "fastdds", "fastdds"));
}

// ---- A real vehicle on the bus (issue 11)
// ---------------------------------------------------------------------------- A request with an inertia (products of
// inertia included), a 0.5 N·m torque limit and "T_s": "min", solved by optimal_torque, flown open loop by the
// rigid-body sim (Euler's equations driven by the profile's feedforward torque), judged by the monitor. Expected
// numbers: T is exactly what `poinsot solve` finds for the same line (the planner takes the same path; the solver is
// deterministic); the torque peaks on its binding axis within the 0.1% of the minimum-T search below 0.5 N·m; the flown
// attitude lands within 1e-3 arcsec (RK4 at 100 Hz of the exact dynamics; measured ~1e-8 arcsec in tester.sim).
const std::string kRigidRequest =
    R"({"id":"rigid-min-T","q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],)"
    R"("w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],)"
    R"("qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],)"
    R"("wT_rad_s":[0,0,-0.0098333333333333328],"T_s":"min","T_max_s":600,"method":"optimal_torque",)"
    R"("inertia_kg_m2":[[120,-4,2.5],[-4,210,-7],[2.5,-7,290]],"limits":{"torque_Nm":0.5}})";
constexpr double kTorqueLimitNm = 0.5;

void fly_rigid_min_T(const std::string& test, int domain, const std::string& planner_backend,
                     const std::string& sim_backend, const std::string& monitor_backend) {
  const std::string dir = test_dir(test);
  // The same line through `poinsot solve`: the T the planner must find.
  { std::ofstream(dir + "/rigid.jsonl") << kRigidRequest << "\n"; }
  Process solve("solve", bin("poinsot"), {"solve", "--input", dir + "/rigid.jsonl"}, dir);
  const auto solve_exit = solve.wait(60s);
  ASSERT_TRUE(solve_exit && solve_exit->exited && solve_exit->code == 0) << solve.stdout_text();
  const auto solved = json_lines(solve.stdout_text());
  ASSERT_EQ(solved.size(), 1U);
  const double T_solve = solved[0]["T_s"].get<double>();

  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on(planner_backend));
  Process sim("sim", bin("poinsot-sim"),
              with_domain(domain, {"--time-mode", "afap", "--exit-after", "1", "--dynamics", "rigid_body"}), dir,
              on(sim_backend));
  Process monitor("monitor", bin("poinsot-monitor"),
                  // The minimum-T search is 88 optimal_torque solves: under ASan it takes longer than the default
                  // 3 s status timeout, which would count it as a missing answer.
                  with_domain(domain, {"--exit-after", "1", "--timeout", "90", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001", "--status-timeout", "60"}),
                  dir, on(monitor_backend));
  Process request("request", bin("poinsot"),
                  with_domain(domain, {"request", "--json", kRigidRequest, "--timeout", "60"}), dir,
                  on(planner_backend));
  const auto req_exit = request.wait(90s);
  EXPECT_TRUE(req_exit && req_exit->exited && req_exit->code == 0) << request.stdout_text() << request.stderr_text();
  const auto answers = json_lines(request.stdout_text());
  ASSERT_EQ(answers.size(), 1U) << request.stdout_text();
  const json& a = answers[0];
  ASSERT_EQ(a.value("status", ""), "ok") << a.dump();
  const json& p = a["profile"];
  EXPECT_EQ(p["method"], "optimal_torque");
  EXPECT_EQ(p["T_s"].get<double>(), T_solve);  // bit for bit: the same solver path
  EXPECT_EQ(p["binding_limit"].get<std::string>().rfind("torque_Nm[", 0), 0U) << p.dump();
  double peak = 0.0;
  for (const auto& v : p["peak_torque_Nm"]) peak = std::max(peak, v.get<double>());
  EXPECT_LE(peak, kTorqueLimitNm);
  EXPECT_GT(peak, kTorqueLimitNm * 0.997);
  EXPECT_NEAR(p["J_torque"].get<double>(), solved[0]["J_torque"].get<double>(), 1e-12 * p["J_torque"].get<double>());

  const auto sim_exit = sim.wait(90s);
  EXPECT_TRUE(sim_exit && sim_exit->exited && sim_exit->code == 0) << sim.stderr_text();
  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim.stderr_text();
  EXPECT_LT(reports[0].value("terminal_attitude_error_arcsec", 1e9), kTerminalBoundArcsec) << reports[0].dump();
  EXPECT_LT(reports[0].value("terminal_rate_error_rad_s", 1e9), 1e-9);

  const auto mon_exit = monitor.wait(90s);
  EXPECT_TRUE(mon_exit && mon_exit->exited && mon_exit->code == 0) << monitor.stdout_text() << monitor.stderr_text();
  const json summary = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(summary.is_discarded());
  ASSERT_EQ(summary["verdicts"].size(), 1U) << summary.dump();
  const json& v = summary["verdicts"][0];
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_LT(v["reference_mismatch_rad"].get<double>(), 1e-9);
  EXPECT_EQ(v["T_s"].get<double>(), T_solve);
  EXPECT_TRUE(v.value("min_T", false));
  ASSERT_TRUE(v.contains("limits")) << v.dump();
  const json& l = v["limits"];
  EXPECT_TRUE(l["ok"].get<bool>());
  double law_peak = 0.0, flown_peak = 0.0;
  for (int k = 0; k < 3; ++k) {
    law_peak = std::max(law_peak, l["law_peak_torque_Nm"][k].get<double>());
    flown_peak = std::max(flown_peak, l["flown_peak_torque_Nm"][k].get<double>());
  }
  EXPECT_NEAR(law_peak, peak, 1e-9);      // the monitor's own dense check of the decoded law
  EXPECT_LE(flown_peak, kTorqueLimitNm);  // commanded by the sim, at the telemetry samples
  // 10 Hz samples of a smooth torque whose peak is at an end of the manoeuvre: telemetry is best effort, so under
  // load the first few samples can be lost (measured once: 0.4873 for a law peak of 0.4996).
  EXPECT_GT(flown_peak, 0.95 * kTorqueLimitNm);
  EXPECT_GE(v["telemetry_samples"].get<int>(), static_cast<int>(8 * T_solve));  // 10 Hz, best effort
  EXPECT_EQ(summary["counts"]["missing_status"].get<int>(), 0);
  EXPECT_EQ(summary["counts"]["incompatible_qos"].get<int>(), 0);
  std::printf(
      "rigid body, min T = %.6g s (binding %s), peak torque %.6f N m (flown %.6f), terminal error sim %.3g "
      "arcsec, monitor %.3g arcsec\n",
      T_solve, p["binding_limit"].get<std::string>().c_str(), peak, flown_peak,
      reports[0].value("terminal_attitude_error_arcsec", -1.0), v["terminal_attitude_error_arcsec"].get<double>());
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << "planner did not exit cleanly on SIGTERM: " << pl.code;
}

TEST_F(Components, RigidBodyMinTFastDds) {
  fly_rigid_min_T("RigidBodyMinTFastDds", 135, "fastdds", "fastdds", "fastdds");
}
TEST_F(Components, RigidBodyMinTCyclone) {
  fly_rigid_min_T("RigidBodyMinTCyclone", 136, "cyclonedds", "cyclonedds", "cyclonedds");
}
TEST_F(Components, RigidBodyMinTFastPlannerCycloneSimMonitor) {
  fly_rigid_min_T("RigidBodyMinTFastPlannerCycloneSimMonitor", 137, "fastdds", "cyclonedds", "cyclonedds");
}
TEST_F(Components, RigidBodyMinTCyclonePlannerFastSimMonitor) {
  fly_rigid_min_T("RigidBodyMinTCyclonePlannerFastSimMonitor", 138, "cyclonedds", "fastdds", "fastdds");
}

// A bad request is answered "rejected" with its code, and the planner answers the next one.
TEST_F(Components, BadRequestRejectedPlannerKeepsServing) {
  const std::string dir = test_dir("BadRequestRejectedPlannerKeepsServing");
  const int domain = 185;
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on("fastdds"));
  const std::string bad_norm =
      R"({"id":"bad-norm","q0":[2,0,0,0],"w0_rad_s":[0,0,0],"qT":[1,0,0,0],"wT_rad_s":[0,0,0],"T_s":10})";
  const std::string bad_T =
      R"({"id":"bad-T","q0":[1,0,0,0],"w0_rad_s":[0,0,0],"qT":[0,1,0,0],"wT_rad_s":[0,0,0],"T_s":-1})";
  const std::string bad_rate =
      R"({"id":"bad-rate","q0":[1,0,0,0],"w0_rad_s":[100,0,0],"qT":[0,1,0,0],"wT_rad_s":[0,0,0],"T_s":10})";
  {
    Process request("request1", bin("poinsot"),
                    with_domain(domain, {"request", "--json", bad_norm, "--json", bad_T, "--json", bad_rate, "--json",
                                         kPaperRequest, "--timeout", "20"}),
                    dir, on("fastdds"));
    const auto ex = request.wait(40s);
    ASSERT_TRUE(ex && ex->exited);
    EXPECT_EQ(ex->code, 1);  // documented: 1 when any answer is rejected or failed
    const auto a = json_lines(request.stdout_text());
    ASSERT_EQ(a.size(), 4U) << request.stdout_text();
    EXPECT_EQ(a[0]["status"], "rejected");
    EXPECT_EQ(a[0]["error"]["code"], "non_unit_quaternion");
    EXPECT_EQ(a[1]["status"], "rejected");
    EXPECT_EQ(a[1]["error"]["code"], "bad_duration");
    EXPECT_EQ(a[2]["status"], "rejected");
    EXPECT_EQ(a[2]["error"]["code"], "rate_out_of_bounds");
    EXPECT_EQ(a[3]["status"], "ok");
  }
  EXPECT_TRUE(planner.running());
  {
    const std::string good = R"({"id":"after-bad","q0":[1,0,0,0],"w0_rad_s":[0,0,0],"qT":[0.7071067811865476,0,0,)"
                             R"(0.7071067811865476],"wT_rad_s":[0,0,0],"T_s":20})";
    Process request("request2", bin("poinsot"), with_domain(domain, {"request", "--json", good, "--timeout", "20"}),
                    dir, on("fastdds"));
    const auto ex = request.wait(40s);
    ASSERT_TRUE(ex && ex->exited);
    EXPECT_EQ(ex->code, 0) << request.stdout_text() << request.stderr_text();
    const auto a = json_lines(request.stdout_text());
    ASSERT_EQ(a.size(), 1U);
    EXPECT_EQ(a[0]["status"], "ok");
    EXPECT_EQ(a[0]["profile"]["method"], "eigenaxis");  // rest-to-rest about one axis: the exact case
  }
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  // Every sample the planner received is an answer or a duplicate: a requester's probe may reach it more than
  // once (tools/request.cpp), and is answered once.
  std::smatch m;
  const std::string log = planner.stderr_text();
  ASSERT_TRUE(
      std::regex_search(log, m, std::regex(R"(received (\d+), answered 5 \(rejected 3, failed 0\), duplicates (\d+))")))
      << log;
  EXPECT_EQ(std::stoi(m[1]), 5 + std::stoi(m[2])) << log;
}

// SIGKILL the planner with requests outstanding, start another: the requester re-sends every unanswered request
// with the same id, so every request still gets exactly one status. Cyclone here, because a SIGKILLed Fast DDS
// process necessarily leaves its shared-memory files behind (the teardown check would rightly fail).
TEST_F(Components, PlannerKilledAndRestartedAnswersEveryRequest) {
  const std::string dir = test_dir("PlannerKilledAndRestartedAnswersEveryRequest");
  const int domain = 186;
  constexpr int kRequests = 20;
  auto planner_a = std::make_unique<Process>("planner-a", bin("poinsot-planner"),
                                             with_domain(domain, {"--inject-delay-ms", "100", "--instance", "a"}), dir,
                                             on("cyclonedds"));
  // The answers as the bus carries them: the monitor prints one line per status (the planner logs them at debug).
  Process monitor("monitor", bin("poinsot-monitor"), with_domain(domain, {"--output-dir", ""}), dir, on("cyclonedds"));
  ASSERT_TRUE(wait_for_text(monitor, "planner/a seen", 30s, false)) << monitor.stderr_text();
  Process request(
      "request", bin("poinsot"),
      with_domain(domain, {"request", "--json", kPaperRequest, "--repeat", std::to_string(kRequests), "--no-profile",
                           "--resend-period", "0.5", "--timeout", "60", "--summary", dir + "/request-summary.json"}),
      dir, on("cyclonedds"));
  // Wait until planner A has answered a few (100 ms each), then kill it mid-batch.
  ASSERT_TRUE(wait_for_text(monitor, "paper-6.6-6.7-2: ok", 60s, true)) << monitor.stdout_text();
  const ExitStatus killed = planner_a->kill9();
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.code, SIGKILL);
  Process planner_b("planner-b", bin("poinsot-planner"), with_domain(domain, {"--instance", "b"}), dir,
                    on("cyclonedds"));
  const auto ex = request.wait(90s);
  ASSERT_TRUE(ex && ex->exited);
  EXPECT_EQ(ex->code, 0) << request.stdout_text() << request.stderr_text();
  const auto a = json_lines(request.stdout_text());
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kRequests));
  std::set<std::string> ids;
  for (const auto& j : a) {
    EXPECT_EQ(j["status"], "ok") << j.dump();
    EXPECT_EQ(j["statuses_received"], 1) << j.dump();
    ids.insert(j["request_id"].get<std::string>());
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kRequests));
  const json summary = json::parse(read_file(dir + "/request-summary.json"));
  EXPECT_GT(summary["resends"].get<int>(), 0);  // some were outstanding when A died
  EXPECT_EQ(summary["duplicate_statuses"].get<int>(), 0);
  const ExitStatus b = planner_b.terminate();
  EXPECT_TRUE(b.exited && b.code == 0);
  std::smatch m;
  const std::string log_b = planner_b.stderr_text();
  ASSERT_TRUE(std::regex_search(log_b, m, std::regex("answered (\\d+)"))) << log_b;
  const int answered_by_b = std::stoi(m[1]);
  EXPECT_GT(answered_by_b, 0);
  EXPECT_LT(answered_by_b, kRequests);  // A really answered some before it died
  std::printf(
      "planner fault: requests sent %d, answered %zu (each exactly once), lost 0; planner A SIGKILLed after "
      "answering some, planner B answered %d; %d re-sends\n",
      kRequests, ids.size(), answered_by_b, summary["resends"].get<int>());
}

// 1,000 requests from one process: exactly 1,000 statuses, no duplicates, none lost (seen by the requester and,
// independently, by the monitor).
TEST_F(Components, BurstOfThousandRequests) {
  const std::string dir = test_dir("BurstOfThousandRequests");
  const int domain = 187;
  constexpr int kRequests = 1000;
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on("fastdds"));
  // The monitor's "missing answer" deadline is the requester's: this test is about loss, and under a sanitizer the
  // 1,000th status comes several seconds after its request (the default 3 s alarmed on 278 of them under ASan).
  Process monitor(
      "monitor", bin("poinsot-monitor"),
      with_domain(domain, {"--output-dir", "", "--summary", dir + "/monitor-summary.json", "--status-timeout", "60"}),
      dir, on("fastdds"));
  Process request("request", bin("poinsot"),
                  with_domain(domain, {"request", "--json", kPaperRequest, "--repeat", std::to_string(kRequests),
                                       "--no-profile", "--timeout", "60", "--summary", dir + "/request-summary.json"}),
                  dir, on("fastdds"));
  const auto ex = request.wait(90s);
  ASSERT_TRUE(ex && ex->exited);
  EXPECT_EQ(ex->code, 0) << request.stderr_text();
  const auto a = json_lines(request.stdout_text());
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kRequests));
  std::set<std::string> ids;
  int ok = 0;
  for (const auto& j : a) {
    ids.insert(j["request_id"].get<std::string>());
    ok += j["status"] == "ok" ? 1 : 0;
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kRequests));
  EXPECT_EQ(ok, kRequests);
  const json s = json::parse(read_file(dir + "/request-summary.json"));
  EXPECT_EQ(s["status_samples"].get<int>(), kRequests);
  EXPECT_EQ(s["duplicate_statuses"].get<int>(), 0);
  EXPECT_EQ(s["timeout"].get<int>(), 0);
  // elapsed_s splits into the wait for the probe's answer and the burst after it.
  EXPECT_GE(s["probe_s"].get<double>(), 0.0);
  EXPECT_GT(s["burst_s"].get<double>(), 0.0);
  EXPECT_NEAR(s["probe_s"].get<double>() + s["burst_s"].get<double>(), s["elapsed_s"].get<double>(), 1e-6);
  // Stop the monitor once it has printed a line for every answer (one per first status of an id), not after a
  // fixed pause: at ASan speed its reader may still be catching up here.
  EXPECT_TRUE(wait_for_count(monitor, " (solve ", kRequests, 60s));
  const ExitStatus mon = monitor.terminate();
  EXPECT_TRUE(mon.exited && mon.code == 0) << monitor.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  EXPECT_NE(planner.stderr_text().find("answered 1000 (rejected 0, failed 0)"), std::string::npos)
      << planner.stderr_text();
  const json ms = json::parse(read_file(dir + "/monitor-summary.json"));
  EXPECT_EQ(ms["counts"]["statuses"].get<int>(), kRequests);
  EXPECT_EQ(ms["counts"]["missing_status"].get<int>(), 0);
  std::printf("burst: %d requests, %d statuses, latency p50 %.1f ms p99 %.1f ms max %.1f ms, %.2f s, %d re-sends\n",
              kRequests, s["status_samples"].get<int>(), s["latency_ms_p50"].get<double>(),
              s["latency_ms_p99"].get<double>(), s["latency_ms_max"].get<double>(), s["elapsed_s"].get<double>(),
              s["resends"].get<int>());
}

// A sim that starts after the profile was published still receives it (transient-local) and flies it.
TEST_F(Components, LateStartingSimFliesCurrentProfile) {
  const std::string dir = test_dir("LateStartingSimFliesCurrentProfile");
  const int domain = 188;
  // A 3 s lead (epoch = answer + 3 s, UNIX time): the late sim is up before the epoch and flies all of it.
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--epoch-lead", "3"}), dir, on("fastdds"));
  {
    Process request("request", bin("poinsot"), with_domain(domain, {"request", "--json", kPaperRequest}), dir,
                    on("fastdds"));
    const auto ex = request.wait(40s);
    ASSERT_TRUE(ex && ex->exited);
    ASSERT_EQ(ex->code, 0) << request.stdout_text() << request.stderr_text();
  }
  // No pause needed: the planner writes the profile before the ok status that `poinsot request` exited 0 on, so it
  // is in the planner's transient-local history already; the sim is late by construction.
  Process sim("sim", bin("poinsot-sim"), with_domain(domain, {"--time-mode", "afap", "--exit-after", "1"}), dir,
              on("fastdds"));
  const auto ex = sim.wait(30s);
  ASSERT_TRUE(ex && ex->exited);
  EXPECT_EQ(ex->code, 0);
  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim.stderr_text();
  EXPECT_EQ(reports[0]["request_id"], "paper-6.6-6.7");
  EXPECT_LT(reports[0]["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_EQ(reports[0]["steps"].get<int>(), 6000);  // 60 s at 100 Hz
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
}

}  // namespace
}  // namespace poinsot::itest
