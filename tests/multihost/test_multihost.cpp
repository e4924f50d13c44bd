// Multi-host tests (label multihost): planner, sim, monitor and the test harness (`poinsot request`) on four hosts
// of one link, made of network namespaces by tests/multihost/netns.sh (198.18.0.1 .. .4 on eth0, a bridge between
// them, no default route, nothing else reachable). Each process uses a network variant of the DDS configuration
// (config/network, docs/deploy.md): UDPv4 only, no shared memory, so every sample really crosses the link (Fast DDS
// shared memory would cross namespaces through the common /dev/shm). The Cyclone files are used as shipped; the Fast
// files with the one edit they document, the host's own address in interfaceWhiteList (Fast DDS 2.9 takes no
// interface name there).
//
// Each test has its own test bed (namespace prefix) and domain id (224..229, 231, 232; the secure ones 228 and 229: the
// shipped governance covers domains 0..230), so they may run in parallel; the test bed is removed by the Testbed
// destructor, and a leftover of a killed run by the next `up` of the same name. Where namespaces cannot be made (not
// root, no iproute2, no veth), every test is skipped with the reason.
//
// Expected numbers as in tests/integration/test_components.cpp: J·T³ of the paper's manoeuvre 0.47813 (NOTES.md §2),
// terminal attitude error < 1e-3 arcsec (profile verified to 1e-9, RK4 at 100 Hz).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <stdexcept>
#include <thread>

#include "dds_test.hpp"
#include "process.hpp"

#ifndef POINSOT_SOURCE_DIR
#error "POINSOT_SOURCE_DIR must be defined"
#endif
#ifndef POINSOT_TEST_PKI
#error "POINSOT_TEST_PKI must be defined"
#endif
#ifndef POINSOT_NETWORK_CONFIG_DIR
#error "POINSOT_NETWORK_CONFIG_DIR must be defined"
#endif

namespace poinsot::itest {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

constexpr double kPaperJnd = 0.47813;
constexpr double kTerminalBoundArcsec = 1e-3;
const std::string kIp = "/usr/sbin/ip";
const std::string kNetns = std::string(POINSOT_SOURCE_DIR) + "/tests/multihost/netns.sh";
const std::map<std::string, std::string> kAddress = {
    {"planner", "198.18.0.1"}, {"sim", "198.18.0.2"}, {"monitor", "198.18.0.3"}, {"ctl", "198.18.0.4"}};

// Runs a command to completion; its exit code (-1 when it did not exit normally within the time).
int run(const std::string& dir, const std::string& name, const std::string& exe, const std::vector<std::string>& args,
        std::string* err = nullptr) {
  Process p(name, exe, args, dir);
  const auto ex = p.wait(60s);
  if (err != nullptr) *err = p.stderr_text();
  return ex && ex->exited ? ex->code : -1;
}

// Four hosts on one link, for the lifetime of the object (RAII: removed even when the test fails or throws).
class Testbed {
 public:
  Testbed(std::string prefix, std::string dir) : prefix_(std::move(prefix)), dir_(std::move(dir)) {
    std::string err;
    up_ = run(dir_, "netns-up", kNetns, {"up", prefix_}, &err) == 0;
    if (!up_) error_ = err;
  }
  ~Testbed() { (void)run(dir_, "netns-down", kNetns, {"down", prefix_}); }
  Testbed(const Testbed&) = delete;
  Testbed& operator=(const Testbed&) = delete;

  [[nodiscard]] bool up() const { return up_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::string ns(const std::string& host) const { return prefix_ + "-" + host; }

  /// `ip netns exec <host> <exe> <args>`: ip execs the program in place, so signals reach it directly.
  [[nodiscard]] std::vector<std::string> on_host(const std::string& host, const std::string& exe,
                                                 const std::vector<std::string>& args) const {
    std::vector<std::string> a{"netns", "exec", ns(host), exe};
    a.insert(a.end(), args.begin(), args.end());
    return a;
  }
  bool cut(const std::string& host) { return run(dir_, "netns-cut", kNetns, {"cut", prefix_, host}) == 0; }
  bool restore(const std::string& host) { return run(dir_, "netns-restore", kNetns, {"restore", prefix_, host}) == 0; }
  /// UDP/IP packets received on the host's link: proof that the traffic crossed it.
  long rx_packets(const std::string& host) {
    Process p("rx-" + host, kIp, {"-n", ns(host), "-s", "-j", "link", "show", "eth0"}, dir_);
    (void)p.wait(10s);
    const json j = json::parse(p.stdout_text(), nullptr, false);
    if (j.is_discarded() || j.empty()) return -1;
    return j[0]["stats64"]["rx"]["packets"].get<long>();
  }

 private:
  std::string prefix_, dir_, error_;
  bool up_ = false;
};

// The DDS configuration file of `host` for `backend` and `variant` (unicast | multicast), as docs/deploy.md says to
// deploy it: Cyclone's as shipped, Fast's with this host's address in interfaceWhiteList (the line marked (1)).
std::string dds_config(const std::string& dir, const std::string& host, const std::string& backend,
                       const std::string& variant) {
  std::string shipped = std::string(POINSOT_NETWORK_CONFIG_DIR) + "/" + backend + "-" + variant + ".xml";
  const std::string original = read_file(shipped);
  if (original.find("<!-- (1) -->") == std::string::npos && backend == "fastdds") {
    throw std::runtime_error(shipped + ": missing, or without the interfaceWhiteList line marked (1)");
  }
  if (backend == "cyclonedds") return shipped;
  const std::string text = std::regex_replace(original, std::regex(R"(<address>[0-9.]+</address>( *<!-- \(1\) -->))"),
                                              "<address>" + kAddress.at(host) + "</address>$1");
  std::string out = dir + "/" + backend + "-" + variant + "-" + host + ".xml";
  std::ofstream(out) << text;
  return out;
}

class Multihost : public DdsTest {
 protected:
  void SetUp() override {
    DdsTest::SetUp();  // first: the /dev/shm check in TearDown runs even for a skipped test
    std::string why;
    const std::string dir =
        test_dir(std::string("check-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    if (run(dir, "netns-check", kNetns, {"check"}, &why) != 0) {
      GTEST_SKIP() << "multihost test skipped: " << why;
    }
  }
};

struct Vendors {
  std::string planner, sim, monitor, request;
};

// Planner, sim (as fast as possible), monitor and requester on four hosts: request → status → profile → flown →
// judged, all over UDP on the test link.
// With `security_dir` set, every process runs with DDS Security from that credentials directory (docs/security.md)
// and its governance and permissions documents unchanged.
void fly_paper_case(const std::string& test, const std::string& prefix, int domain, const Vendors& v,
                    const std::string& variant, const std::string& security_dir = "") {
  const std::string dir = test_dir(test);
  Testbed bed(prefix, dir);
  ASSERT_TRUE(bed.up()) << bed.error();
  const auto args = [&](const std::string& host, const std::string& backend, std::vector<std::string> a) {
    a.insert(a.end(), {"--transport", backend, "--dds-config", dds_config(dir, host, backend, variant), "--domain",
                       std::to_string(domain)});
    if (!security_dir.empty()) a.insert(a.end(), {"--security-dir", security_dir});
    return a;
  };
  const long rx_before = bed.rx_packets("planner");
  Process planner("planner", kIp, bed.on_host("planner", bin("poinsot-planner"), args("planner", v.planner, {})), dir);
  Process sim("sim", kIp,
              bed.on_host("sim", bin("poinsot-sim"), args("sim", v.sim, {"--time-mode", "afap", "--exit-after", "1"})),
              dir);
  Process monitor("monitor", kIp,
                  bed.on_host("monitor", bin("poinsot-monitor"),
                              args("monitor", v.monitor,
                                   {"--exit-after", "1", "--timeout", "90", "--output-dir", dir, "--summary",
                                    dir + "/monitor-summary.json", "--bound", "0.001"})),
                  dir);
  // A deployed monitor runs before the flight; here it starts with it, so wait until it has found the planner and
  // the sim (their heartbeats): a sim flying as fast as possible would otherwise finish before mixed-vendor
  // discovery completes, and the monitor would see no telemetry.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_for_text(monitor, "planner/planner-1 seen", 60s, false)) << monitor.stderr_text();
  ASSERT_TRUE(wait_for_text(monitor, "sim/sim-1 seen", 60s, false)) << monitor.stderr_text();
  const double discovery_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Process request(
      "request", kIp,
      bed.on_host("ctl", bin("poinsot"),
                  [&] {
                    std::vector<std::string> a{"request", "--input",
                                               std::string(POINSOT_SOURCE_DIR) + "/config/demo_maneuver.jsonl",
                                               "--timeout", "60"};
                    a.insert(a.end(), {"--transport", v.request, "--dds-config",
                                       dds_config(dir, "ctl", v.request, variant), "--domain", std::to_string(domain)});
                    if (!security_dir.empty()) a.insert(a.end(), {"--security-dir", security_dir});
                    return a;
                  }()),
      dir);
  const auto req_exit = request.wait(90s);
  ASSERT_TRUE(req_exit && req_exit->exited) << request.stderr_text();
  EXPECT_EQ(req_exit->code, 0) << request.stdout_text() << request.stderr_text();
  const auto answers = json_lines(request.stdout_text());
  ASSERT_EQ(answers.size(), 1U) << request.stdout_text();
  const json& answer = answers[0];
  EXPECT_EQ(answer.value("status", ""), "ok") << answer.dump();
  ASSERT_TRUE(answer.contains("profile") && answer["profile"].is_object()) << answer.dump();
  EXPECT_NEAR(answer["profile"]["J_nd"].get<double>(), kPaperJnd, 5e-6);

  const auto sim_exit = sim.wait(90s);
  ASSERT_TRUE(sim_exit && sim_exit->exited) << sim.stderr_text();
  EXPECT_EQ(sim_exit->code, 0) << sim.stderr_text();
  const auto reports = json_lines(sim.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim.stderr_text();
  EXPECT_EQ(reports[0].value("request_id", ""), "paper-6.6-6.7");
  EXPECT_LT(reports[0].value("terminal_attitude_error_arcsec", 1e9), kTerminalBoundArcsec) << reports[0].dump();

  const auto mon_exit = monitor.wait(90s);
  ASSERT_TRUE(mon_exit && mon_exit->exited) << monitor.stdout_text() << monitor.stderr_text();
  EXPECT_EQ(mon_exit->code, 0) << monitor.stdout_text() << monitor.stderr_text();
  const json summary = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(summary.is_discarded());
  ASSERT_EQ(summary["verdicts"].size(), 1U) << summary.dump();
  const json& verdict = summary["verdicts"][0];
  EXPECT_TRUE(verdict["pass"].get<bool>()) << verdict.dump();
  EXPECT_LT(verdict["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_LT(verdict["reference_mismatch_rad"].get<double>(), 1e-9);
  EXPECT_GE(verdict["telemetry_samples"].get<int>(), 500);  // 601 sent at 10 Hz over 60 s, best effort
  EXPECT_EQ(summary["counts"]["missing_status"].get<int>(), 0);
  EXPECT_EQ(summary["counts"]["incompatible_qos"].get<int>(), 0);

  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << "planner did not exit cleanly on SIGTERM: " << pl.code;
  if (!security_dir.empty()) {
    for (const Process* p : {&planner, &sim, &monitor}) {
      EXPECT_NE(p->stderr_text().find("DDS Security: on"), std::string::npos) << p->name() << p->stderr_text();
    }
  }
  const long rx = bed.rx_packets("planner") - rx_before;
  EXPECT_GT(rx, 50) << "the planner's host received almost nothing on its link";
  std::printf(
      "%s over the link: J_nd %.4f, terminal attitude error sim %.3g arcsec, monitor %.3g arcsec, %d "
      "telemetry samples, status latency %.2f ms, %ld packets into the planner's host; monitor found planner and sim "
      "%.2f s after start\n",
      variant.c_str(), answer["profile"]["J_nd"].get<double>(),
      reports[0].value("terminal_attitude_error_arcsec", -1.0), verdict["terminal_attitude_error_arcsec"].get<double>(),
      verdict["telemetry_samples"].get<int>(), answer.value("latency_ms", -1.0), rx, discovery_s);
}

TEST_F(Multihost, FlightFastDdsUnicast) {
  fly_paper_case("FlightFastDdsUnicast", "pmh224", 224, {"fastdds", "fastdds", "fastdds", "fastdds"}, "unicast");
}
TEST_F(Multihost, FlightCycloneUnicast) {
  fly_paper_case("FlightCycloneUnicast", "pmh225", 225, {"cyclonedds", "cyclonedds", "cyclonedds", "cyclonedds"},
                 "unicast");
}
// Mixed: each host on the other vendor than its neighbour.
TEST_F(Multihost, FlightMixedUnicast) {
  fly_paper_case("FlightMixedUnicast", "pmh226", 226, {"fastdds", "cyclonedds", "fastdds", "cyclonedds"}, "unicast");
}
TEST_F(Multihost, FlightMixedMulticast) {
  fly_paper_case("FlightMixedMulticast", "pmh227", 227, {"cyclonedds", "fastdds", "cyclonedds", "fastdds"},
                 "multicast");
}

// DDS Security over the link: the network variants with the security documents as they are (authentication,
// access control, encryption), one vendor at a time (mixed-vendor secure handshakes fail: docs/security.md).
TEST_F(Multihost, FlightSecureFastDdsUnicast) {
  fly_paper_case("FlightSecureFastDdsUnicast", "pmh228", 228, {"fastdds", "fastdds", "fastdds", "fastdds"}, "unicast",
                 POINSOT_TEST_PKI);
}
TEST_F(Multihost, FlightSecureCycloneMulticast) {
  fly_paper_case("FlightSecureCycloneMulticast", "pmh229", 229,
                 {"cyclonedds", "cyclonedds", "cyclonedds", "cyclonedds"}, "multicast", POINSOT_TEST_PKI);
}

// The planner's host is cut off (link down) in the middle of a burst and comes back: the monitor raises lost
// liveliness for the planner while it is away, and after the link returns every request has exactly one answer
// (the requester re-sends unanswered ids; the planner de-duplicates them and answers each id once).
void planner_cut_off_mid_burst(const std::string& test, const std::string& prefix, int domain,
                               const std::string& backend) {
  constexpr int kRequests = 100;
  const std::string dir = test_dir(test);
  Testbed bed(prefix, dir);
  ASSERT_TRUE(bed.up()) << bed.error();
  const auto args = [&](const std::string& host, std::vector<std::string> a) {
    a.insert(a.end(), {"--transport", backend, "--dds-config", dds_config(dir, host, backend, "unicast"), "--domain",
                       std::to_string(domain)});
    return a;
  };
  // 40 ms per request: the burst lasts ~4 s of planner work, long enough to cut the link in its middle.
  Process planner("planner", kIp,
                  bed.on_host("planner", bin("poinsot-planner"), args("planner", {"--inject-delay-ms", "40"})), dir);
  Process monitor("monitor", kIp,
                  bed.on_host("monitor", bin("poinsot-monitor"),
                              args("monitor", {"--output-dir", "", "--status-timeout", "120", "--liveliness-timeout",
                                               "3", "--summary", dir + "/monitor-summary.json"})),
                  dir);
  ASSERT_TRUE(wait_for_text(monitor, "planner/planner-1 seen", 30s, false)) << monitor.stderr_text();
  Process request(
      "request", kIp,
      bed.on_host("ctl", bin("poinsot"),
                  args("ctl", {"request", "--input", std::string(POINSOT_SOURCE_DIR) + "/config/demo_maneuver.jsonl",
                               "--repeat", std::to_string(kRequests), "--no-profile", "--resend-period", "1",
                               "--timeout", "120", "--summary", dir + "/request-summary.json"})),
      dir);
  // Cut once the planner has answered a few; keep it away well past the monitor's 3 s liveliness timeout, but less
  // than the 10 s participant lease, so that the peers keep each other and the reliable protocol resumes.
  ASSERT_TRUE(wait_for_text(monitor, "paper-6.6-6.7-10: ok", 60s, true)) << monitor.stdout_text();
  ASSERT_TRUE(bed.cut("planner"));
  const auto cut_at = std::chrono::steady_clock::now();
  const bool alarmed = wait_for_text(monitor, "ALARM: lost liveliness: planner/planner-1", 15s, true);
  std::this_thread::sleep_for(1s);
  ASSERT_TRUE(bed.restore("planner"));
  const double cut_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut_at).count();
  EXPECT_TRUE(alarmed) << monitor.stdout_text();
  EXPECT_TRUE(wait_for_text(monitor, "planner/planner-1 alive again", 30s, true)) << monitor.stdout_text();

  const auto ex = request.wait(150s);
  ASSERT_TRUE(ex && ex->exited) << request.stderr_text();
  EXPECT_EQ(ex->code, 0) << request.stderr_text();
  const auto a = json_lines(request.stdout_text());
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kRequests)) << request.stdout_text();
  std::set<std::string> ids;
  int ok = 0;
  for (const auto& j : a) {
    ids.insert(j["request_id"].get<std::string>());
    ok += j["status"] == "ok" ? 1 : 0;
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kRequests));
  EXPECT_EQ(ok, kRequests);
  const json s = json::parse(read_file(dir + "/request-summary.json"));
  EXPECT_EQ(s["timeout"].get<int>(), 0);
  const ExitStatus mon = monitor.terminate();
  EXPECT_TRUE(mon.exited && mon.code == 0) << monitor.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  // Exactly once on the planner's side: kRequests answered, everything else it received was a duplicate.
  std::smatch m;
  const std::string log = planner.stderr_text();
  ASSERT_TRUE(std::regex_search(log, m,
                                std::regex(R"(received (\d+), answered (\d+) \(rejected 0, failed 0\), )"
                                           R"(duplicates (\d+))")))
      << log;
  EXPECT_EQ(std::stoi(m[2]), kRequests) << log;
  EXPECT_EQ(std::stoi(m[1]), kRequests + std::stoi(m[3])) << log;
  const json ms = json::parse(read_file(dir + "/monitor-summary.json"));
  EXPECT_GE(ms["counts"]["liveliness_lost"].get<int>(), 1);
  std::printf(
      "%s: planner cut off mid-burst for %.1f s: %d requests, %zu answered (each once), planner received %s "
      "(%s duplicates), requester re-sends %d, duplicate statuses %d, elapsed %.1f s, latency max %.0f ms\n",
      backend.c_str(), cut_s, kRequests, ids.size(), m[1].str().c_str(), m[3].str().c_str(), s["resends"].get<int>(),
      s["duplicate_statuses"].get<int>(), s["elapsed_s"].get<double>(), s["latency_ms_max"].get<double>());
}

TEST_F(Multihost, PlannerCutOffMidBurstFastDds) {
  planner_cut_off_mid_burst("PlannerCutOffMidBurstFastDds", "pmh231", 231, "fastdds");
}
TEST_F(Multihost, PlannerCutOffMidBurstCyclone) {
  planner_cut_off_mid_burst("PlannerCutOffMidBurstCyclone", "pmh232", 232, "cyclonedds");
}

}  // namespace
}  // namespace poinsot::itest
