// The operations decisions (issue 13 items 3-5) under the Tester harness, in one process: the watchdog's verdicts
// at chosen times, the event table against docs/events.md, the event log's numbering and bounds, the parameter
// table's checks (YAML and flag alike, unknown keys), and the planner itself on the inproc transport turning
// `degraded` and back, with the events and heartbeats it publishes recorded as histories. The multi-process proof
// over real DDS is tests/operations.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "planner.hpp"
#include "poinsot/component/events.hpp"
#include "poinsot/component/parameters.hpp"
#include "poinsot/component/watchdog.hpp"
#include "poinsot/transport/transport.hpp"
#include "poll.hpp"
#include "tester.hpp"

namespace pc = poinsot::component;
namespace tp = poinsot::transport;
using poinsot::tester::History;
using namespace std::chrono_literals;
using Clock = pc::Watchdog::Clock;

TEST(OperationsTester, WatchdogIsOverdueOnlyAfterThePeriodWithWorkInHand) {
  pc::Watchdog w(1s);
  const Clock::time_point t0{Clock::duration(1'000'000'000'000)};
  EXPECT_FALSE(w.overdue(t0 + 1h)) << "idle is never overdue";
  EXPECT_EQ(w.held(t0), Clock::duration::zero());
  w.begin(t0);
  EXPECT_FALSE(w.overdue(t0 + 999ms));
  EXPECT_FALSE(w.overdue(t0 + 1s)) << "exactly the period is on time";
  EXPECT_TRUE(w.overdue(t0 + 1s + 1ns));
  EXPECT_EQ(w.held(t0 + 2500ms), 2500ms);
  EXPECT_EQ(w.held(t0 - 1s), Clock::duration::zero()) << "a clock read before begin() is not negative";
  w.end();
  EXPECT_FALSE(w.overdue(t0 + 10s));
  w.begin(t0 + 10s);  // the next request starts a new period
  EXPECT_FALSE(w.overdue(t0 + 10500ms));
  EXPECT_TRUE(w.overdue(t0 + 11001ms));
}

TEST(OperationsTester, EventTableHasUniqueIdsAndNamesAndIsTheDocsTable) {
  std::map<std::uint32_t, std::string> ids;
  std::set<std::string> names;
  for (const pc::EventInfo& e : pc::kEventTable) {
    const auto id = static_cast<std::uint32_t>(e.id);
    EXPECT_TRUE(ids.emplace(id, std::string(e.name)).second) << "duplicate id " << id;
    EXPECT_TRUE(names.insert(std::string(e.name)).second) << "duplicate name " << e.name;
    EXPECT_LE(e.name.size(), tp::kMaxIdLength);
    EXPECT_EQ(&pc::event_info(e.id), &e);
    EXPECT_EQ(pc::find_event(id), &e);
  }
  EXPECT_EQ(pc::find_event(999), nullptr);
  // docs/events.md: | id | `name` | severity | ... rows, exactly the table's.
  std::ifstream in(POINSOT_EVENTS_DOC);
  ASSERT_TRUE(in) << POINSOT_EVENTS_DOC;
  const std::regex row(R"(^\| (\d+) \| `(\w+)` \| (info|warning|error) \|)");
  std::map<std::uint32_t, std::string> documented;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const auto id = static_cast<std::uint32_t>(std::stoul(m[1]));
    documented[id] = m[2];
    const pc::EventInfo* e = pc::find_event(id);
    ASSERT_NE(e, nullptr) << "docs/events.md lists id " << id << " that the table does not have";
    EXPECT_EQ(e->name, m[2].str());
    EXPECT_EQ(tp::to_string(e->severity), m[3].str()) << e->name;
  }
  EXPECT_EQ(documented, ids);
}

TEST(OperationsTester, EventMessageIsNumberedBoundedAndValid) {
  const std::string long_text(2000, 'x');
  const tp::EventReport e = pc::make_event("planner", "p-1", pc::EventId::request_rejected, long_text, 7, 1.7e9);
  EXPECT_TRUE(tp::validate(e).ok());
  EXPECT_EQ(e.text.size(), tp::kMaxEventTextLength);
  EXPECT_EQ(e.event_id, 10U);
  EXPECT_EQ(e.event_name, "request_rejected");
  EXPECT_EQ(e.severity, tp::EventSeverity::warning);
  EXPECT_EQ(e.event_sequence, 7U);
  EXPECT_EQ(e.schema_version, tp::kSchemaVersion);
  EXPECT_EQ(pc::make_event("p", "i", pc::EventId::degraded, "", 1, 0).severity, tp::EventSeverity::error);
  // UNIX time: after 2026-01-01 (1767225600 s), before 2100.
  EXPECT_GT(pc::unix_time_s(), 1767225600.0);
  EXPECT_LT(pc::unix_time_s(), 4102444800.0);

  // Raised before a writer exists: numbered and kept, up to the capacity; the rest counted as dropped.
  pc::EventLog log("planner", "p-1");
  const auto level = spdlog::get_level();
  spdlog::set_level(spdlog::level::err);  // a thousand warnings in the test's output say nothing
  for (std::size_t i = 0; i < pc::kEventQueueCapacity + 5; ++i) log.raise(pc::EventId::request_dropped, "x");
  spdlog::set_level(level);
  EXPECT_EQ(log.raised(), pc::kEventQueueCapacity);
  EXPECT_EQ(log.dropped(), 5U);
}

// The same range check for a YAML value and for its flag; unknown keys and wrong shapes named.
TEST(OperationsTester, ParameterTableChecksYamlLikeFlagsAndRefusesUnknownKeys) {
  std::size_t capacity = 10;
  double period = 1.0;
  pc::ParameterTable t("planner");
  t.add("queue_capacity", "--queue-capacity", capacity, "pending", CLI::Range(std::size_t{1}, std::size_t{100}))
      .add("watchdog_period_s", "", period, "watchdog [s]", CLI::Range(0.05, 60.0));

  const auto yaml_error = [&](const std::string& text) -> std::string {
    try {
      const YAML::Node root = YAML::Load(text);
      pc::check_known_keys(root, {&t});
      t.read_yaml(root);
    } catch (const std::exception& e) {
      return e.what();
    }
    return {};
  };
  EXPECT_EQ(yaml_error("planner: {queue_capacity: 100, watchdog_period_s: 0.05}"), "");
  EXPECT_EQ(capacity, 100U);
  EXPECT_DOUBLE_EQ(period, 0.05);
  EXPECT_EQ(yaml_error("planner: {queue_capacity: 101}"), "planner.queue_capacity: Value 101 not in range 1 to 100");
  EXPECT_EQ(yaml_error("planner: {queue_capacity: 0}"), "planner.queue_capacity: Value 0 not in range 1 to 100");
  EXPECT_EQ(capacity, 100U) << "a refused value leaves the field alone";
  EXPECT_NE(yaml_error("planner: {watchdog_period_s: 1000}").find("planner.watchdog_period_s: Value 1000 not in"),
            std::string::npos);
  EXPECT_EQ(yaml_error("planner: {queue_kapacity: 5}"), "unknown configuration key planner.queue_kapacity");
  EXPECT_EQ(yaml_error("plannr: {queue_capacity: 5}"), "unknown configuration key plannr");
  EXPECT_EQ(yaml_error("planner: 5"), "planner: not a mapping of keys");
  EXPECT_EQ(yaml_error("[planner]"), "the configuration is not a mapping of sections (common:, ...)");
  EXPECT_EQ(yaml_error(""), "");

  // The flag: CLI11 applies the same validator.
  CLI::App app;
  t.add_flags(app);
  std::string flag_error;
  try {
    app.parse(std::vector<std::string>{"101", "--queue-capacity"});  // CLI11 takes them reversed
  } catch (const CLI::ParseError& e) {
    flag_error = e.what();
  }
  EXPECT_EQ(flag_error, "--queue-capacity: Value 101 not in range 1 to 100");
  EXPECT_EQ(t.effective(), "planner: queue_capacity=100, watchdog_period_s=0.05");
  EXPECT_NE(t.help_text().find("planner.watchdog_period_s (YAML only) double"), std::string::npos) << t.help_text();
}

namespace {

template <class R>
auto take(R&& r) {
  if (!r) throw std::runtime_error(r.error().message());
  return std::forward<R>(r).value();
}

// The planner on the inproc bus with its ports recorded: heartbeats and events out, final statuses out.
struct PlannerOnInproc {
  explicit PlannerOnInproc(int domain, poinsot::planner::PlannerConfig config) {
    pc::CommonOptions c;
    c.transport = "inproc";
    c.domain_id = domain;
    c.instance = "p-test";
    c.log_level = "warn";
    c.heartbeat_period_s = 60.0;  // only the heartbeats a state change publishes at once, and the first
    planner = std::make_unique<poinsot::planner::Planner>(c, std::move(config));
    tp::ParticipantOptions po;
    po.domain_id = domain;
    participant = take(tp::make_participant(tp::Backend::inproc, po));
    heartbeat_reader.emplace(take(participant->create_reader<tp::Heartbeat>([this](const tp::Heartbeat& h) {
      std::lock_guard lock(m);
      states.push(h.lifecycle_state);
    })));
    event_reader.emplace(take(participant->create_reader<tp::EventReport>([this](const tp::EventReport& e) {
      std::lock_guard lock(m);
      events.push(e);
    })));
    status_reader.emplace(take(participant->create_reader<tp::ManeuverStatus>([this](const tp::ManeuverStatus& s) {
      if (!tp::is_final(s.code)) return;  // `accepted` comes before each answer
      std::lock_guard lock(m);
      statuses.push(s);
      outputs.push("status " + s.request_id);
    })));
    profile_reader.emplace(take(participant->create_reader<tp::ReferenceProfile>([this](const tp::ReferenceProfile& p) {
      std::lock_guard lock(m);
      profiles.push(p);
      outputs.push("profile " + p.request_id);
    })));
    writer.emplace(take(participant->create_writer<tp::ManeuverRequest>()));
    command_writer.emplace(take(participant->create_writer<tp::ManeuverCommand>()));
  }
  // The planner first: its shutdown still publishes (the final heartbeat and events) into the histories below.
  ~PlannerOnInproc() { planner.reset(); }
  PlannerOnInproc(const PlannerOnInproc&) = delete;
  PlannerOnInproc& operator=(const PlannerOnInproc&) = delete;
  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
    return poinsot::test::poll_under(m, pred, timeout);
  }
  std::size_t count(pc::EventId id) {
    std::lock_guard lock(m);
    return events.count([id](const tp::EventReport& e) { return e.event_id == static_cast<std::uint32_t>(id); });
  }

  std::unique_ptr<tp::Participant> participant;
  std::optional<tp::Reader<tp::Heartbeat>> heartbeat_reader;
  std::optional<tp::Reader<tp::EventReport>> event_reader;
  std::optional<tp::Reader<tp::ManeuverStatus>> status_reader;
  std::optional<tp::Reader<tp::ReferenceProfile>> profile_reader;
  std::optional<tp::Writer<tp::ManeuverRequest>> writer;
  std::optional<tp::Writer<tp::ManeuverCommand>> command_writer;
  std::unique_ptr<poinsot::planner::Planner> planner;
  std::mutex m;
  History<std::string> states;
  History<tp::EventReport> events;
  History<tp::ManeuverStatus> statuses;
  History<tp::ReferenceProfile> profiles;
  History<std::string> outputs;  ///< "profile <id>" and "status <id>", in the order the planner wrote them
};

}  // namespace

TEST(OperationsTester, PlannerDegradedWhileTheWorkerHoldsARequestAndBackAfter) {
  poinsot::planner::PlannerConfig config;
  config.watchdog_period_s = 0.2;
  config.inject_delay_ms = 400;  // the worker holds each request 0.4 s: stuck, for a 0.2 s watchdog
  PlannerOnInproc t(31, config);
  t.planner->set_configuration({"planner: watchdog_period_s=0.2"});
  ASSERT_TRUE(t.planner->configure());
  ASSERT_TRUE(t.planner->activate());
  ASSERT_TRUE(t.wait_for([&] { return t.events.size() == 2; }, 2s)) << "configuration and activated";
  EXPECT_EQ(t.count(pc::EventId::configuration), 1U);
  EXPECT_EQ(t.count(pc::EventId::activated), 1U);

  // Idle: never degraded, however late the check.
  t.planner->check_watchdog(Clock::now() + 1h);
  EXPECT_EQ(t.planner->state(), pc::LifecycleState::active);

  ASSERT_TRUE(t.writer->write(poinsot::tester::paper_request("held")).ok());
  // Checked as if 0.3 s later than now (the period is 0.2 s): degraded as soon as the worker holds the request.
  // One event naming the request, a heartbeat at once.
  const auto end = Clock::now() + 5s;
  while (t.planner->state() != pc::LifecycleState::degraded && Clock::now() < end) {
    t.planner->check_watchdog(Clock::now() + 300ms);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(t.planner->state(), pc::LifecycleState::degraded);
  t.planner->check_watchdog(Clock::now() + 350ms);  // no second event for the same stall
  ASSERT_TRUE(
      t.wait_for([&] { return t.events.count([](const tp::EventReport& e) { return e.event_id == 40; }) == 1; }, 2s));
  {
    std::lock_guard lock(t.m);
    EXPECT_EQ(t.states.last(), "degraded");
    const tp::EventReport& e = t.events.last();
    EXPECT_EQ(e.event_name, "degraded");
    EXPECT_EQ(e.severity, tp::EventSeverity::error);
    EXPECT_NE(e.text.find("request held"), std::string::npos) << e.text;
    EXPECT_EQ(e.component_name, "planner");
    EXPECT_EQ(e.instance_name, "p-test");
  }
  // The answer comes (ok: the stall was only slow); the next check goes back to active with `recovered`.
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 1; }, 10s));
  // The worker leaves the watchdog right after writing the status.
  const auto end2 = Clock::now() + 5s;
  while (t.planner->state() != pc::LifecycleState::active && Clock::now() < end2) {
    t.planner->check_watchdog(Clock::now());
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(t.planner->state(), pc::LifecycleState::active);
  ASSERT_TRUE(
      t.wait_for([&] { return t.events.count([](const tp::EventReport& e) { return e.event_id == 41; }) == 1; }, 2s));
  {
    std::lock_guard lock(t.m);
    EXPECT_EQ(t.statuses.at(0).code, tp::StatusCode::ok);
    EXPECT_EQ(t.states.last(), "active");
    EXPECT_EQ(t.states.count([](const std::string& s) { return s == "degraded"; }), 1U);
    // Numbered 1, 2, ... in the order raised.
    for (std::size_t i = 0; i < t.events.size(); ++i) EXPECT_EQ(t.events.at(i).event_sequence, i + 1);
  }
  EXPECT_EQ(t.count(pc::EventId::degraded), 1U);
  EXPECT_EQ(t.count(pc::EventId::recovered), 1U);
  t.planner->shutdown();  // writes what is queued before it returns
  EXPECT_EQ(t.count(pc::EventId::finalized), 1U);
  std::lock_guard lock(t.m);
  EXPECT_EQ(t.states.last(), "finalized");
}

TEST(OperationsTester, PlannerRaisesOneEventPerRejectionWithTheCode) {
  PlannerOnInproc t(32, {});
  ASSERT_TRUE(t.planner->configure());
  ASSERT_TRUE(t.planner->activate());
  auto bad = poinsot::tester::paper_request("bad-T");
  bad.T_s = -1.0;
  ASSERT_TRUE(t.writer->write(bad).ok());
  ASSERT_TRUE(t.writer->write(bad).ok());  // a duplicate: counted, not answered, no event
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 1; }, 10s));
  ASSERT_TRUE(
      t.wait_for([&] { return t.events.count([](const tp::EventReport& e) { return e.event_id == 10; }) == 1; }, 2s));
  std::this_thread::sleep_for(100ms);
  std::lock_guard lock(t.m);
  const auto& e = *std::find_if(t.events.all().begin(), t.events.all().end(),
                                [](const tp::EventReport& x) { return x.event_id == 10; });
  EXPECT_EQ(e.text.rfind("request bad-T (sc-1): bad_duration: ", 0), 0U) << e.text;
  EXPECT_EQ(e.severity, tp::EventSeverity::warning);
  EXPECT_EQ(t.events.count([](const tp::EventReport& x) { return x.event_id == 10; }), 1U);
}

// --- The worker pool (worker_threads > 1, issue 15) --------------------------------------------------------------

namespace {

using poinsot::planner::Planner;

/// Spacecraft ids "<prefix>00", "<prefix>01", ... until each of the two workers serves at least `per_lane`.
std::vector<std::string> spacecraft_on_both_lanes(const std::string& prefix, std::size_t per_lane) {
  std::vector<std::string> ids;
  std::size_t on[2] = {0, 0};
  for (int i = 0; on[0] < per_lane || on[1] < per_lane; ++i) {
    const std::string id = prefix + (i < 10 ? "0" : "") + std::to_string(i);
    ++on[Planner::lane_of(id, 2)];
    ids.push_back(id);
  }
  return ids;
}

std::string first_on_lane(std::size_t lane, const std::string& prefix) {
  for (int i = 0;; ++i) {
    std::string id = prefix + std::to_string(i);
    if (Planner::lane_of(id, 2) == lane) return id;
  }
}

tp::ManeuverCommand command(const std::string& id, const std::string& spacecraft, tp::CommandKind kind,
                            const std::string& target = "") {
  tp::ManeuverCommand c;
  c.command_id = id;
  c.spacecraft_id = spacecraft;
  c.requester = "test";
  c.kind = kind;
  c.target_request_id = target;
  return c;
}

}  // namespace

TEST(OperationsTester, ShardOfASpacecraftIsFixedAndEveryWorkerGetsSome) {
  // One worker: everything on it. Several: FNV-1a of the id, so the shard never changes between runs or builds.
  EXPECT_EQ(Planner::lane_of("sc-1", 1), 0U);
  EXPECT_EQ(Planner::lane_of("", 4), 14695981039346656037ULL % 4);  // FNV-1a's offset basis: the hash of ""
  std::size_t on[4] = {0, 0, 0, 0};
  for (int i = 0; i < 1000; ++i) ++on[Planner::lane_of("sc-" + std::to_string(i), 4)];
  for (std::size_t n : on) EXPECT_GT(n, 200U) << "1000 ids over 4 workers";
}

// Two workers, 20+ spacecraft on both, 8 requests each (pairs of auto then quasi_optimal, spacecraft after spacecraft),
// every first one re-sent, one bad request per spacecraft: each request answered exactly once, each spacecraft's
// answers in its request order, each ok answer's profile written before its status, with the paper's costs.
TEST(OperationsTester, PlannerPoolOfTwoAnswersEachRequestOnceInEachSpacecraftsOrder) {
  poinsot::planner::PlannerConfig config;
  config.worker_threads = 2;
  config.status_retention = 16;  // retirement runs all along, from both workers
  PlannerOnInproc t(33, config);
  ASSERT_TRUE(t.planner->configure());
  ASSERT_TRUE(t.planner->activate());
  const std::vector<std::string> fleet = spacecraft_on_both_lanes("sc-", 10);
  constexpr int kRounds = 8;
  std::map<std::string, std::vector<std::string>> expected;  // spacecraft -> request ids in request order
  // Pairs back to back, spacecraft after spacecraft: a slow auto then a fast quasi_optimal of the same spacecraft, so
  // that a planner splitting one spacecraft over two workers would let the second overtake the first.
  for (int pair = 0; pair < kRounds / 2; ++pair) {
    for (const std::string& sc : fleet) {
      for (int k = 2 * pair; k < 2 * pair + 2; ++k) {
        auto r = poinsot::tester::paper_request(sc + "-" + std::to_string(k), sc);
        r.method = k % 2 == 0 ? "auto" : "quasi_optimal";
        if (k == 3) r.T_s = -1.0;  // rejected bad_duration, in its place in the order
        ASSERT_TRUE(t.writer->write(r).ok());
        if (k == 0) {
          ASSERT_TRUE(t.writer->write(r).ok());  // a re-send: a duplicate, never a second answer
        }
        expected[sc].push_back(r.request_id);
      }
    }
  }
  const std::size_t n = fleet.size() * kRounds;
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() >= n; }, 120s)) << t.statuses.size() << " of " << n;
  std::this_thread::sleep_for(100ms);  // nothing more may come
  t.planner->shutdown();
  std::lock_guard lock(t.m);
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, n);
  std::map<std::string, std::vector<std::string>> answered;
  std::map<std::string, std::size_t> written_at;  // "profile <id>" / "status <id>" -> position in outputs
  for (std::size_t i = 0; i < t.outputs.size(); ++i) written_at.emplace(t.outputs.at(i), i);
  std::map<std::string, double> J_nd;
  for (const tp::ReferenceProfile& p : t.profiles.all()) J_nd[p.request_id] = p.J_nd;
  for (const tp::ManeuverStatus& s : t.statuses.all()) {
    answered[s.spacecraft_id].push_back(s.request_id);
    const int k = std::stoi(s.request_id.substr(s.request_id.rfind('-') + 1));
    if (k == 3) {
      EXPECT_EQ(s.code, tp::StatusCode::rejected) << s.request_id;
      EXPECT_EQ(s.error_code, "bad_duration") << s.request_id;
      continue;
    }
    ASSERT_EQ(s.code, tp::StatusCode::ok) << s.request_id << ": " << s.error_code << " " << s.error_message;
    ASSERT_TRUE(written_at.contains("profile " + s.request_id)) << s.request_id;
    EXPECT_LT(written_at.at("profile " + s.request_id), written_at.at("status " + s.request_id)) << s.request_id;
    // Paper §9: the closed form's 0.47967, the true optimum's 0.47813 (auto picks the lower).
    EXPECT_NEAR(J_nd.at(s.request_id), k % 2 == 0 ? 0.47813 : 0.47967, 5e-5) << s.request_id;
  }
  EXPECT_EQ(answered, expected);  // every request once, each spacecraft in its own order
  EXPECT_EQ(t.events.count([](const tp::EventReport& e) {
    return e.event_id == static_cast<std::uint32_t>(pc::EventId::request_rejected);
  }),
            fleet.size());
}

// Commands go to the worker of their spacecraft, ahead of its queue: a cancel and an abort on each worker's
// spacecraft, and a cancel that overtakes its request.
TEST(OperationsTester, PlannerPoolCommandsReachTheWorkerOfTheirSpacecraft) {
  poinsot::planner::PlannerConfig config;
  config.worker_threads = 2;
  PlannerOnInproc t(34, config);
  ASSERT_TRUE(t.planner->configure());
  ASSERT_TRUE(t.planner->activate());
  const std::string a = first_on_lane(0, "sc-a");
  const std::string b = first_on_lane(1, "sc-b");
  ASSERT_TRUE(t.writer->write(poinsot::tester::paper_request("a-1", a)).ok());
  ASSERT_TRUE(t.writer->write(poinsot::tester::paper_request("b-1", b)).ok());
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 2; }, 30s));
  ASSERT_TRUE(t.command_writer->write(command("cancel-b-1", b, tp::CommandKind::cancel, "b-1")).ok());
  ASSERT_TRUE(t.command_writer->write(command("abort-a", a, tp::CommandKind::abort)).ok());
  ASSERT_TRUE(t.command_writer->write(command("cancel-b-2", b, tp::CommandKind::cancel, "b-2")).ok());
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 4; }, 30s));
  ASSERT_TRUE(t.writer->write(poinsot::tester::paper_request("b-2", b)).ok());
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 5; }, 30s));
  t.planner->shutdown();
  std::lock_guard lock(t.m);
  POINSOT_ASSERT_HISTORY_SIZE(t.statuses, 5);
  std::map<std::string, std::vector<std::string>> by_request;  // request -> "code error_code", in order
  for (const tp::ManeuverStatus& s : t.statuses.all()) {
    by_request[s.request_id].push_back(std::string(tp::to_string(s.code)) + " " + s.error_code);
  }
  using V = std::vector<std::string>;
  EXPECT_EQ(by_request["a-1"], (V{"ok ", "cancelled aborted"}));
  EXPECT_EQ(by_request["b-1"], (V{"ok ", "cancelled cancelled"}));
  EXPECT_EQ(by_request["b-2"], (V{"cancelled cancelled"}));  // answered cancelled without a solve
}

// The watchdog looks at every worker: a request stuck on the second one turns the planner degraded and names it.
TEST(OperationsTester, PlannerPoolWatchdogSeesTheSecondWorker) {
  poinsot::planner::PlannerConfig config;
  config.worker_threads = 2;
  config.watchdog_period_s = 0.2;
  config.inject_delay_ms = 400;
  PlannerOnInproc t(35, config);
  ASSERT_TRUE(t.planner->configure());
  ASSERT_TRUE(t.planner->activate());
  ASSERT_TRUE(t.writer->write(poinsot::tester::paper_request("held-2", first_on_lane(1, "sc-"))).ok());
  const auto end = Clock::now() + 5s;
  while (t.planner->state() != pc::LifecycleState::degraded && Clock::now() < end) {
    t.planner->check_watchdog(Clock::now() + 300ms);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(t.planner->state(), pc::LifecycleState::degraded);
  ASSERT_TRUE(
      t.wait_for([&] { return t.events.count([](const tp::EventReport& e) { return e.event_id == 40; }) == 1; }, 2s));
  {
    std::lock_guard lock(t.m);
    const tp::EventReport& e = *std::find_if(t.events.all().begin(), t.events.all().end(),
                                             [](const tp::EventReport& x) { return x.event_id == 40; });
    EXPECT_NE(e.text.find("worker 2 of 2 has held request held-2"), std::string::npos) << e.text;
  }
  ASSERT_TRUE(t.wait_for([&] { return t.statuses.size() == 1; }, 10s));
  const auto end2 = Clock::now() + 5s;
  while (t.planner->state() != pc::LifecycleState::active && Clock::now() < end2) {
    t.planner->check_watchdog(Clock::now());
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(t.planner->state(), pc::LifecycleState::active);
  t.planner->shutdown();
}
