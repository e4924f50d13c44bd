// The three components in one process on the inproc transport: the paper manoeuvre requested, planned, flown and
// judged, with every component thread running (request callbacks, the planner's worker, heartbeats, the sim's
// integration loop, the monitor's poll). The multi-process DDS tests prove the system; this one exists so that the
// sanitizer builds see the components' own threading — TSan above all, which cannot run the DDS tests against the
// uninstrumented vendor libraries (scripts/sanitize.sh).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include <unistd.h>

#include "monitor.hpp"
#include "planner.hpp"
#include "poinsot/client/requester.hpp"
#include "poinsot/component/shutdown.hpp"
#include "poinsot/transport/transport.hpp"
#include "sim.hpp"

namespace {

namespace pc = poinsot::component;
namespace tp = poinsot::transport;
using namespace std::chrono_literals;

pc::CommonOptions inproc_options(const std::string& instance) {
  pc::CommonOptions c;
  c.transport = "inproc";
  c.domain_id = 11;
  c.instance = instance;
  c.log_level = "warn";
  c.heartbeat_period_s = 0.05;  // many heartbeats during the short flight: more concurrency to check
  return c;
}

tp::ManeuverRequest paper_request() {
  tp::ManeuverRequest r;
  r.requester = "test";
  r.spacecraft_id = "sc-1";
  r.request_id = "paper-inproc";
  r.q0 = {0.79509256194387445, 0.2980972113136322, -0.39749628143968069, 0.34779674637665642};
  r.w0_rad_s = {0.0045649999999999996, -0.00398, -0.0050000000000000001};
  r.qT = {0.84436290552569382, 0.39839012480118052, -0.32601353643525854, 0.14849837135162386};
  r.wT_rad_s = {0.0, 0.0, -0.0098333333333333328};
  r.T_s = 60.0;
  r.method = "quasi_optimal";
  return r;
}

}  // namespace

TEST(ComponentsInproc, PaperFlightWithEveryComponentThread) {
  pc::Shutdown shutdown;  // first: blocks the signals before any thread exists
  const std::string summary =
      (std::filesystem::temp_directory_path() / ("poinsot-inproc-monitor-" + std::to_string(::getpid()) + ".json"))
          .string();

  poinsot::planner::Planner planner(inproc_options("planner-1"), {});
  poinsot::sim::SimConfig sim_config;
  sim_config.time_mode = "afap";
  sim_config.exit_after = 1;
  poinsot::sim::Sim sim(inproc_options("sim-1"), sim_config);
  poinsot::monitor::MonitorConfig monitor_config;
  monitor_config.output_dir = "";
  monitor_config.plot = "none";
  monitor_config.exit_after = 1;
  monitor_config.timeout_s = 60.0;
  monitor_config.summary_file = summary;
  poinsot::monitor::Monitor monitor(inproc_options("monitor-1"), monitor_config);
  ASSERT_TRUE(planner.configure() && planner.activate());
  ASSERT_TRUE(sim.configure() && sim.activate());
  ASSERT_TRUE(monitor.configure() && monitor.activate());

  int flown = -1;
  std::thread sim_thread([&] { flown = sim.run(shutdown); });
  std::thread monitor_thread([&] {
    while (monitor.poll()) std::this_thread::sleep_for(5ms);
  });

  // The requester is poinsot::client's, as `poinsot request` uses it: probe, then collect the one answer.
  poinsot::client::RequesterOptions ro;
  ro.backend = tp::Backend::inproc;
  ro.participant.domain_id = 11;
  auto requester = poinsot::client::Requester::create(std::move(ro));
  ASSERT_TRUE(requester.ok()) << requester.error().message();
  const auto handle = (*requester)->add(paper_request());
  ASSERT_TRUE((*requester)->wait_for_planner(std::chrono::seconds(10)));
  ASSERT_EQ((*requester)->probe(handle, 1s, poinsot::client::Clock::now() + 30s, nullptr),
            poinsot::client::Outcome::done);
  sim_thread.join();  // exit_after 1: returns once the manoeuvre is flown
  monitor_thread.join();
  EXPECT_EQ(flown, 1);
  (*requester)->inspect([&](const poinsot::client::Requester::View& v) {
    const poinsot::client::Tracked& t = v.requests.at(handle);
    ASSERT_TRUE(t.status.has_value());
    EXPECT_EQ(t.status->code, tp::StatusCode::ok) << t.status->error_code << ": " << t.status->error_message;
    EXPECT_EQ(t.statuses, 1);  // a probe re-send is a duplicate to the planner: never a second answer
    ASSERT_TRUE(t.profile.has_value());
    EXPECT_NEAR(t.profile->J_nd, 0.47967, 5e-5);  // paper §9
  });
  monitor.shutdown();
  EXPECT_EQ(monitor.exit_code(), 0);
  sim.shutdown();
  planner.shutdown();

  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << summary;
  const nlohmann::json s = nlohmann::json::parse(in);
  std::filesystem::remove(summary);
  ASSERT_EQ(s["verdicts"].size(), 1U) << s.dump();
  const nlohmann::json& v = s["verdicts"][0];
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  // The flown terminal attitude is the requested one: the planner's law verified to 1e-9, the sim's RK4 at 100 Hz.
  EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), 1e-3) << v.dump();
}
