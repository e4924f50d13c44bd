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
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/profile_codec.hpp"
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

// The monitor looks at a manoeuvre only while something is in progress for it (an answer awaited, a flight, a
// stop); every new sample for it makes it looked at again. Here: 200 answered manoeuvres that are never flown, one
// request that is never answered, and one answered manoeuvre whose telemetry comes only after many polls found
// nothing to do for it. Its flight must still be judged (the law itself: zero error, to the verification's 1e-9),
// the unanswered one still flagged, and nothing else.
TEST(ComponentsInproc, MonitorJudgesAFlightThatStartsLongAfterItsAnswer) {
  constexpr int kDomain = 12;
  const std::string summary =
      (std::filesystem::temp_directory_path() / ("poinsot-inproc-monitor-late-" + std::to_string(::getpid()) + ".json"))
          .string();
  poinsot::monitor::MonitorConfig config;
  config.output_dir = "";
  config.plot = "none";
  config.status_timeout_s = 0.2;
  config.summary_file = summary;
  pc::CommonOptions options = inproc_options("monitor-1");
  options.domain_id = kDomain;
  poinsot::monitor::Monitor monitor(options, config);
  ASSERT_TRUE(monitor.configure() && monitor.activate());

  tp::ParticipantOptions po;
  po.domain_id = kDomain;
  auto bus = tp::make_participant(tp::Backend::inproc, po);
  ASSERT_TRUE(bus.ok()) << bus.error().message();
  auto requests = (*bus)->create_writer<tp::ManeuverRequest>();
  auto statuses = (*bus)->create_writer<tp::ManeuverStatus>();
  auto profiles = (*bus)->create_writer<tp::ReferenceProfile>();
  auto telemetry = (*bus)->create_writer<tp::AttitudeTelemetry>();
  ASSERT_TRUE(requests.ok() && statuses.ok() && profiles.ok() && telemetry.ok());

  const auto answer = [&](tp::ManeuverRequest r) -> std::optional<poinsot::solver::Profile> {
    r.epoch_s = 10.0;
    EXPECT_TRUE(requests->write(r).ok());
    const auto solved = poinsot::solver::solve(tp::spec_of(r));
    EXPECT_TRUE(solved.ok());
    if (!solved.ok()) return std::nullopt;
    auto profile = tp::make_reference_profile(solved.value(), r.spacecraft_id, r.request_id, r.epoch_s);
    EXPECT_TRUE(profile.ok());
    if (!profile.ok()) return std::nullopt;
    tp::ManeuverStatus s;
    s.spacecraft_id = r.spacecraft_id;
    s.request_id = r.request_id;
    s.code = tp::StatusCode::accepted;
    EXPECT_TRUE(statuses->write(s).ok());
    EXPECT_TRUE(profiles->write(*profile).ok());
    s.code = tp::StatusCode::ok;
    EXPECT_TRUE(statuses->write(s).ok());
    return tp::to_solver_profile(*profile).value();
  };
  for (int i = 0; i < 200; ++i) {
    tp::ManeuverRequest r = paper_request();
    r.spacecraft_id = "sc-2";
    r.request_id = "never-flown-" + std::to_string(i);
    answer(r);
  }
  tp::ManeuverRequest unanswered = paper_request();
  unanswered.spacecraft_id = "sc-3";
  unanswered.request_id = "unanswered";
  ASSERT_TRUE(requests->write(unanswered).ok());
  const std::optional<poinsot::solver::Profile> law = answer(paper_request());
  ASSERT_TRUE(law.has_value());
  for (int i = 0; i < 40; ++i) {  // 0.4 s: past the status timeout
    ASSERT_TRUE(monitor.poll());
    std::this_thread::sleep_for(10ms);
  }

  for (int k = 0; k <= 600; ++k) {  // 10 Hz over T = 60 s, the law itself
    const double flight_t_s = 0.1 * k;
    const poinsot::solver::KinematicState s = law->at(flight_t_s);
    tp::AttitudeTelemetry tm;
    tm.spacecraft_id = "sc-1";
    tm.request_id = "paper-inproc";
    tm.t_s = 10.0 + flight_t_s;
    tm.flight_t_s = flight_t_s;
    tm.q = poinsot::solver::to_wxyz(s.q);
    tm.q_ref = tm.q;
    tm.w_rad_s = {s.w.x(), s.w.y(), s.w.z()};
    tm.w_ref_rad_s = tm.w_rad_s;
    ASSERT_TRUE(telemetry->write(tm).ok());
  }
  ASSERT_TRUE(monitor.poll());
  monitor.shutdown();                 // writes the summary
  EXPECT_EQ(monitor.exit_code(), 1);  // the unanswered request

  std::ifstream in(summary);
  ASSERT_TRUE(in.good()) << summary;
  const nlohmann::json s = nlohmann::json::parse(in);
  std::filesystem::remove(summary);
  EXPECT_EQ(s["counts"]["manoeuvres_seen"], 202) << s.dump();
  EXPECT_EQ(s["counts"]["missing_status"], 1) << s.dump();
  EXPECT_EQ(s["counts"]["accepted"], 201) << s.dump();
  ASSERT_EQ(s["verdicts"].size(), 1U) << s.dump();
  const nlohmann::json& v = s["verdicts"][0];
  EXPECT_EQ(v["request_id"], "paper-inproc");
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), 1e-3) << v.dump();
  EXPECT_LT(v["peak_tracking_error_arcsec"].get<double>(), 1e-6) << v.dump();
}
