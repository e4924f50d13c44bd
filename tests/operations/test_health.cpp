// Operations (issue 13 items 3-5) against real component processes on localhost over real DDS, each test on its own
// domain (120..130 are this file's), all with the project's loopback-only configuration (config/*.xml, loaded by the
// transport before any participant; nothing here overrides it). This test process is itself a DDS participant
// (poinsot::transport) that reads heartbeats, events and statuses and writes requests, plus, for the foreign-schema
// test, a raw Cyclone DDS writer that puts on the wire what poinsot::transport refuses to send.
//
// Expected values: docs/events.md (event ids, the degraded state and its timing, the counters), docs/planner.md
// (parameters), component_kit/main.hpp (exit status 2 for a configuration or command-line error).
#include <dds/dds.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "cyclonedds/mapping.hpp"
#include "dds_test.hpp"
#include "poinsot/transport/transport.hpp"
#include "poll.hpp"
#include "process.hpp"

namespace poinsot::itest {
namespace {

namespace tp = poinsot::transport;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class Operations : public DdsTest {};

double since(Clock::time_point t0, Clock::time_point t) {
  return std::chrono::duration<double>(t - t0).count();
}

tp::ManeuverRequest request(const std::string& id, const std::string& method = "auto") {
  tp::ManeuverRequest r;
  r.spacecraft_id = "sc-1";
  r.request_id = id;
  r.requester = "test_operations";
  r.qT = {0.7071067811865476, 0.0, 0.0, 0.7071067811865476};
  r.T_s = 20.0;
  r.method = method;
  return r;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

// The operator's console in this process: every heartbeat (with its arrival time), event and status.
struct Console {
  struct Beat {
    Clock::time_point at;
    tp::Heartbeat hb;
  };
  Console(int domain, tp::Backend backend) {
    tp::ParticipantOptions po;
    po.domain_id = domain;
    po.name = "test_operations";
    auto p = tp::make_participant(backend, po);
    if (!p) throw std::runtime_error(p.error().message());
    participant = std::move(*p);
    auto hr = participant->create_reader<tp::Heartbeat>([this](const tp::Heartbeat& h) {
      const auto now = Clock::now();
      std::lock_guard lock(m);
      beats[h.component_name].push_back({now, h});
    });
    auto er = participant->create_reader<tp::EventReport>([this](const tp::EventReport& e) {
      std::lock_guard lock(m);
      events.push_back(e);
    });
    auto sr = participant->create_reader<tp::ManeuverStatus>([this](const tp::ManeuverStatus& s) {
      if (!tp::is_final(s.code)) return;  // `accepted` comes before each answer
      const auto now = Clock::now();
      std::lock_guard lock(m);
      statuses.try_emplace(s.request_id, now, s);
    });
    auto w = participant->create_writer<tp::ManeuverRequest>();
    if (!hr || !er || !sr || !w) throw std::runtime_error("cannot create endpoints");
    heartbeat_reader.emplace(std::move(*hr));
    event_reader.emplace(std::move(*er));
    status_reader.emplace(std::move(*sr));
    writer.emplace(std::move(*w));
  }
  // Readers first: after a Reader is destroyed its callback is never called again, so none can reach the members
  // below while they are destroyed.
  ~Console() {
    heartbeat_reader.reset();
    event_reader.reset();
    status_reader.reset();
    writer.reset();
    participant.reset();
  }
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;
  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
    return poinsot::test::poll_under(m, pred, timeout);
  }
  /// Under m: the newest heartbeat of `component`, if any.
  const tp::Heartbeat* last(const std::string& component) {
    const auto it = beats.find(component);
    return it == beats.end() || it->second.empty() ? nullptr : &it->second.back().hb;
  }
  /// Under m: events of `component` with `id`.
  std::vector<tp::EventReport> events_of(const std::string& component, std::uint32_t id) {
    std::vector<tp::EventReport> out;
    for (const auto& e : events) {
      if (e.component_name == component && e.event_id == id) out.push_back(e);
    }
    return out;
  }
  /// Re-sends one request (same id) until its status arrives: discovery both ways is then complete (a fresh
  /// writer's first samples can be lost to a reader that has not matched it back, docs/planner.md).
  bool warm_up(const tp::ManeuverRequest& r, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
      if (!writer->write(r)) return false;
      if (wait_for([&] { return statuses.contains(r.request_id); }, 200ms)) return true;
    }
    return false;
  }

  std::unique_ptr<tp::Participant> participant;
  std::optional<tp::Reader<tp::Heartbeat>> heartbeat_reader;
  std::optional<tp::Reader<tp::EventReport>> event_reader;
  std::optional<tp::Reader<tp::ManeuverStatus>> status_reader;
  std::optional<tp::Writer<tp::ManeuverRequest>> writer;
  std::mutex m;
  std::map<std::string, std::vector<Beat>> beats;  // by component name
  std::vector<tp::EventReport> events;
  std::map<std::string, std::pair<Clock::time_point, tp::ManeuverStatus>> statuses;  // first final one per id
};

// A stuck worker (fault injection: inject_delay_ms 3000 against watchdog_period_s 1): the planner's heartbeat says
// "degraded" between 1 s and 2 s after the request was sent (docs/events.md: period + 100 ms check + delivery), once,
// with one `degraded` event naming the request; "active" again once the answer is out (after the 3 s stall), with
// one `recovered`. The monitor prints the events and the state change.
void stuck_worker(const std::string& name, int domain, const std::string& vendor) {
  const std::string dir = test_dir(name);
  const std::string d = std::to_string(domain);
  Process planner("planner", bin("poinsot-planner"),
                  {"--domain", d, "--watchdog-period", "1", "--inject-delay-ms", "3000", "--heartbeat-period", "1"},
                  dir, on(vendor));
  // The monitor's status timeout above the 3 s stall: a slow answer is not a missing one here.
  Process monitor("monitor", bin("poinsot-monitor"), {"--domain", d, "--output-dir", "", "--status-timeout", "10"}, dir,
                  on(vendor));
  Console c(domain, *tp::backend_from_string(vendor));
  ASSERT_TRUE(c.wait_for([&] { return c.last("planner") && c.last("monitor"); }, 30s)) << planner.stderr_text();
  // Warm-up with a request refused before the solve (unknown method: no injected delay), so that the planner is
  // idle and discovery complete when the clock starts.
  ASSERT_TRUE(c.warm_up(request("warm-up", "bang_bang"), 30s)) << planner.stderr_text();
  {
    std::lock_guard lock(c.m);
    ASSERT_EQ(c.last("planner")->lifecycle_state, "active");
  }

  const auto t0 = Clock::now();
  ASSERT_TRUE(c.writer->write(request("held")));
  std::optional<Clock::time_point> degraded_at, active_again_at;
  ASSERT_TRUE(c.wait_for(
      [&] {
        for (const auto& b : c.beats["planner"]) {
          if (b.at >= t0 && b.hb.lifecycle_state == "degraded" && !degraded_at) degraded_at = b.at;
          if (degraded_at && b.at > *degraded_at && b.hb.lifecycle_state == "active") {
            active_again_at = b.at;
            return true;
          }
        }
        return false;
      },
      30s))
      << planner.stderr_text();
  ASSERT_TRUE(c.wait_for([&] { return c.statuses.contains("held"); }, 10s));
  ASSERT_TRUE(c.wait_for([&] { return c.events_of("planner", 41).size() == 1; }, 10s)) << planner.stderr_text();
  ASSERT_TRUE(wait_for_text(monitor, "#41 recovered", 10s, true)) << monitor.stdout_text();
  std::this_thread::sleep_for(500ms);  // room for a wrong second event to show

  const double t_degraded = since(t0, *degraded_at);
  const double t_active = since(t0, *active_again_at);
  std::unique_lock lock(c.m);
  const auto& [status_at, status] = c.statuses.at("held");
  const double t_status = since(t0, status_at);
  std::printf("%s: degraded after %.3f s (watchdog 1 s), answered after %.3f s (stall 3 s), active after %.3f s\n",
              name.c_str(), t_degraded, t_status, t_active);
  EXPECT_GE(t_degraded, 1.0) << "degraded before the watchdog period was over";
  EXPECT_LE(t_degraded, 2.0) << "not degraded within one watchdog period after it was due";
  EXPECT_EQ(status.code, tp::StatusCode::ok) << status.error_code << ": " << status.error_message;
  EXPECT_GE(t_status, 3.0) << "the injected stall is 3 s";
  EXPECT_GE(t_active, 3.0);
  EXPECT_LE(t_active, t_status + 1.0);
  // Honest in between: every heartbeat from the first degraded to the recovery says degraded.
  int degraded_beats = 0;
  for (const auto& b : c.beats["planner"]) {
    if (b.at >= *degraded_at && b.at < *active_again_at) {
      EXPECT_EQ(b.hb.lifecycle_state, "degraded") << "at " << since(t0, b.at) << " s";
      ++degraded_beats;
    }
  }
  EXPECT_GE(degraded_beats, 2) << "the 1 Hz heartbeats during a 2 s degradation";
  const auto degraded_events = c.events_of("planner", 40);
  ASSERT_EQ(degraded_events.size(), 1U);
  EXPECT_EQ(degraded_events[0].event_name, "degraded");
  EXPECT_EQ(degraded_events[0].severity, tp::EventSeverity::error);
  EXPECT_NE(degraded_events[0].text.find("held request held for 1."), std::string::npos) << degraded_events[0].text;
  EXPECT_EQ(c.events_of("planner", 41).size(), 1U);
  EXPECT_EQ(c.events_of("planner", 10).size(), 1U) << "the warm-up's rejection, once (its re-sends are duplicates)";
  const tp::Heartbeat& hb = *c.last("planner");
  EXPECT_EQ(hb.lifecycle_state, "active");
  EXPECT_EQ(hb.answered, 2U);
  EXPECT_EQ(hb.duplicates, hb.received - 2) << "every re-sent warm-up is a duplicate";
  EXPECT_EQ(hb.queue_dropped, 0U);
  EXPECT_EQ(hb.foreign_schema, 0U);

  const std::string out = monitor.stdout_text();
  EXPECT_EQ(count_of(out, "EVENT error planner/planner-1 #40 degraded: worker has held request held for"), 1U) << out;
  EXPECT_EQ(count_of(out, "EVENT info planner/planner-1 #41 recovered"), 1U) << out;
  EXPECT_EQ(count_of(out, "planner/planner-1 degraded\n"), 1U) << out;
  EXPECT_EQ(count_of(out, "planner/planner-1 active again\n"), 1U) << out;
  EXPECT_EQ(count_of(out, "#53 peer_degraded: planner/planner-1 reports degraded"), 1U) << out;
  lock.unlock();  // the middleware's callbacks must not wait while the processes stop
  const ExitStatus p = planner.terminate();
  EXPECT_TRUE(p.exited && p.code == 0) << p.code;
  const ExitStatus mo = monitor.terminate();
  EXPECT_TRUE(mo.exited && mo.code == 0) << mo.code << monitor.stdout_text();
}

TEST_F(Operations, StuckWorkerDegradedFastdds) {
  stuck_worker("StuckWorkerDegradedFastdds", 120, "fastdds");
}
TEST_F(Operations, StuckWorkerDegradedCyclonedds) {
  stuck_worker("StuckWorkerDegradedCyclonedds", 121, "cyclonedds");
}

// A writer of ManeuverRequest straight on Cyclone's C API: it sends whatever schema_version it is given, which
// poinsot::transport's Writer refuses (validate()). It joins the domain that this process' poinsot::transport
// participant created first, so it runs with the same loopback-only configuration.
class RawRequestWriter {
 public:
  explicit RawRequestWriter(int domain) {
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    if (participant_ < 0) throw std::runtime_error("raw participant: " + std::string(dds_strretcode(participant_)));
    const dds_entity_t topic =
        dds_create_topic(participant_, &poinsot_ManeuverRequest_desc, "poinsot/maneuver_request", nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
    writer_ = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (topic < 0 || writer_ < 0) throw std::runtime_error("raw writer");
  }
  ~RawRequestWriter() { dds_delete(participant_); }
  RawRequestWriter(const RawRequestWriter&) = delete;
  RawRequestWriter& operator=(const RawRequestWriter&) = delete;

  [[nodiscard]] int matched() const {
    dds_publication_matched_status_t s{};
    return dds_get_publication_matched_status(writer_, &s) == DDS_RETCODE_OK ? static_cast<int>(s.current_count) : 0;
  }
  [[nodiscard]] bool write(const tp::ManeuverRequest& r, std::uint16_t schema_version) const {
    poinsot_ManeuverRequest w{};
    tp::cyclonedds::to_wire(r, w);
    w.schema_version = schema_version;
    return dds_write(writer_, &w) == DDS_RETCODE_OK;
  }

 private:
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
};

// Requests with schema_version 99 reach the planner and the monitor (both read requests): neither delivers them,
// both count every one in the heartbeat's foreign_schema, each raises exactly one foreign_schema event (30), and the
// monitor prints each component's event once. Ten samples in two bursts: the second burst raises nothing new.
void foreign_schema(const std::string& name, int domain, const std::string& vendor) {
  const std::string dir = test_dir(name);
  const std::string d = std::to_string(domain);
  Process planner("planner", bin("poinsot-planner"), {"--domain", d, "--heartbeat-period", "0.2"}, dir, on(vendor));
  Process monitor("monitor", bin("poinsot-monitor"), {"--domain", d, "--output-dir", "", "--heartbeat-period", "0.2"},
                  dir, on(vendor));
  Console c(domain, tp::Backend::cyclonedds);  // first: creates the domain with the loopback-only configuration
  RawRequestWriter raw(domain);
  ASSERT_TRUE(c.wait_for([&] { return c.last("planner") && c.last("monitor"); }, 30s)) << planner.stderr_text();
  const auto end = Clock::now() + 30s;
  while (raw.matched() < 2 && Clock::now() < end) std::this_thread::sleep_for(10ms);
  ASSERT_GE(raw.matched(), 2) << "planner and monitor request readers";
  // The match is seen from the writer's side first: give the readers' side the same chance (as warm_up does).
  ASSERT_TRUE(c.warm_up(request("warm-up"), 30s));

  const auto counted = [&](std::uint64_t n) {
    return c.wait_for([&] { return c.last("planner")->foreign_schema == n && c.last("monitor")->foreign_schema == n; },
                      30s);
  };
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(raw.write(request("foreign-" + std::to_string(i)), 99));
  ASSERT_TRUE(counted(5)) << "planner " << c.last("planner")->foreign_schema << ", monitor "
                          << c.last("monitor")->foreign_schema;
  for (int i = 5; i < 10; ++i) ASSERT_TRUE(raw.write(request("foreign-" + std::to_string(i)), 99));
  ASSERT_TRUE(counted(10));
  ASSERT_TRUE(wait_for_count(monitor, "#30 foreign_schema", 2, 10s)) << monitor.stdout_text();
  std::this_thread::sleep_for(1s);  // room for a wrong second event to show

  std::unique_lock lock(c.m);
  for (const char* component : {"planner", "monitor"}) {
    SCOPED_TRACE(component);
    const auto e = c.events_of(component, 30);
    ASSERT_EQ(e.size(), 1U);
    EXPECT_EQ(e[0].event_name, "foreign_schema");
    EXPECT_EQ(e[0].severity, tp::EventSeverity::error);
    EXPECT_NE(e[0].text.find("maneuver_request: schema_version 99, this build speaks 3"), std::string::npos)
        << e[0].text;
    EXPECT_EQ(c.last(component)->foreign_schema, 10U);
  }
  // Not delivered: the planner received only the warm-up (and its re-sends) and answered only it.
  const tp::Heartbeat& hb = *c.last("planner");
  EXPECT_EQ(hb.answered, 1U);
  EXPECT_EQ(hb.received, hb.duplicates + 1);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(c.statuses.contains("foreign-" + std::to_string(i)));
  const std::string out = monitor.stdout_text();
  EXPECT_EQ(count_of(out, "EVENT error planner/planner-1 #30 foreign_schema: maneuver_request: schema_version 99"), 1U)
      << out;
  EXPECT_EQ(count_of(out, "EVENT error monitor/monitor-1 #30 foreign_schema: maneuver_request: schema_version 99"), 1U)
      << out;
  EXPECT_EQ(count_of(out, "#30 foreign_schema"), 2U) << out;
  lock.unlock();
  const ExitStatus p = planner.terminate();
  EXPECT_TRUE(p.exited && p.code == 0) << p.code;
  const ExitStatus mo = monitor.terminate();
  EXPECT_TRUE(mo.exited && mo.code == 0) << mo.code;
}

TEST_F(Operations, ForeignSchemaCountedAndRaisedOnceFastdds) {
  foreign_schema("ForeignSchemaCountedAndRaisedOnceFastdds", 122, "fastdds");
}
TEST_F(Operations, ForeignSchemaCountedAndRaisedOnceCyclonedds) {
  foreign_schema("ForeignSchemaCountedAndRaisedOnceCyclonedds", 123, "cyclonedds");
}

struct Refusal {
  ExitStatus status;
  std::string err;
};
Refusal start_refused(const std::string& dir, const std::string& name, const std::string& exe,
                      const std::vector<std::string>& args) {
  Process p(name, bin(exe), args, dir, on("cyclonedds"));
  const auto st = p.wait(20s);
  if (!st) return {p.terminate(), "still running: " + p.stderr_text()};
  return {*st, p.stderr_text()};
}

std::string write_yaml(const std::string& dir, const std::string& name, const std::string& text) {
  std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// An unknown key, in a component's own section, in `common`, or a misspelt section: each component stops at
// start-up with exit status 2 and a message naming the key and the file, before any DDS participant exists.
TEST_F(Operations, UnknownYamlKeyStopsEachComponentAtStartUp) {
  const std::string dir = test_dir("UnknownYamlKeyStopsEachComponentAtStartUp");
  struct Case {
    std::string exe, yaml, key;
  };
  const std::vector<Case> cases{
      {"poinsot-planner", "planner:\n  queue_capacity: 10\n  watchdog_periods: 3\n", "planner.watchdog_periods"},
      {"poinsot-sim", "sim:\n  spacecraft: sc-1\n  time_scael: 5\n", "sim.time_scael"},
      {"poinsot-monitor", "monitor:\n  bound_arcsec: 1\n", "monitor.bound_arcsec"},
      {"poinsot-planner", "common:\n  domian_id: 124\n", "common.domian_id"},
      {"poinsot-sim", "common:\n  domain_id: 124\nsimulator:\n  spacecraft: sc-1\n", "simulator"},
      {"poinsot-monitor", "security:\n  directory: /tmp\n", "security.directory"},
  };
  int i = 0;
  for (const Case& k : cases) {
    SCOPED_TRACE(k.exe + " " + k.key);
    const std::string file = write_yaml(dir, "unknown-" + std::to_string(i), k.yaml);
    const Refusal r =
        start_refused(dir, "unknown-" + std::to_string(i++), k.exe, {"--config", file, "--domain", "124"});
    EXPECT_TRUE(r.status.exited) << r.err;
    EXPECT_EQ(r.status.code, 2) << r.err;
    EXPECT_EQ(r.err, k.exe + ": " + file + ": unknown configuration key " + k.key + "\n");
    EXPECT_EQ(r.err.find("DDS Security"), std::string::npos) << "a participant was being made: " << r.err;
  }
}

// The same range check for a YAML value as for its flag: exit status 2 both ways and the same reason, the YAML one
// naming <section>.<key>, the flag one the flag. Also the file's value below the flag: a good flag does not rescue a
// bad file (the file is refused before the flags are read).
TEST_F(Operations, YamlOutOfRangeValueRejectedLikeTheFlag) {
  const std::string dir = test_dir("YamlOutOfRangeValueRejectedLikeTheFlag");
  struct Case {
    std::string exe, section, key, flag, value, reason;
  };
  const std::vector<Case> cases{
      {"poinsot-planner", "planner", "queue_capacity", "--queue-capacity", "0", "Value 0 not in range 1 to 100000000"},
      {"poinsot-planner", "planner", "watchdog_period_s", "--watchdog-period", "0.01",
       "Value 0.01 not in range 0.050000 to 86400.000000"},
      {"poinsot-sim", "sim", "telemetry_rate_hz", "--telemetry-rate", "0",
       "Value 0 not in range 0.000001 to 1000000000.000000"},
      {"poinsot-monitor", "monitor", "status_timeout_s", "--status-timeout", "0",
       "Value 0 not in range 0.001000 to 86400.000000"},
      {"poinsot-sim", "sim", "exit_after", "--exit-after", "-1", "Value -1 not in range 0 to 1000000000"},
      {"poinsot-monitor", "common", "domain_id", "--domain", "300", "Value 300 not in range 0 to 232"},
      {"poinsot-sim", "common", "log_level", "--log-level", "verbose",
       "verbose not in {trace,debug,info,warn,error,critical,off}"},
  };
  int i = 0;
  for (const Case& k : cases) {
    SCOPED_TRACE(k.exe + " " + k.section + "." + k.key);
    const std::string file =
        write_yaml(dir, "range-" + std::to_string(i), k.section + ":\n  " + k.key + ": " + k.value + "\n");
    const Refusal yaml = start_refused(dir, "range-yaml-" + std::to_string(i), k.exe, {"--config", file});
    std::vector<std::string> flag_args{k.flag, k.value};
    if (k.flag != "--domain") flag_args.insert(flag_args.end(), {"--domain", "125"});
    const Refusal flag = start_refused(dir, "range-flag-" + std::to_string(i), k.exe, flag_args);
    ++i;
    EXPECT_TRUE(yaml.status.exited && yaml.status.code == 2) << yaml.status.code << " " << yaml.err;
    EXPECT_TRUE(flag.status.exited && flag.status.code == 2) << flag.status.code << " " << flag.err;
    EXPECT_EQ(yaml.err, k.exe + ": " + file + ": " + k.section + "." + k.key + ": " + k.reason + "\n");
    EXPECT_NE(flag.err.find(k.flag + ": " + k.reason), std::string::npos) << flag.err;
  }
}

// One declaration per parameter, and everything that lists them says the same: for each component, the keys in
// `--help` (the table's own listing, with each key's flag) are exactly the rows of its docs page's parameter table,
// with the same flag; config/<role>.yaml holds only declared keys and names, for each, exactly the flag `--help`
// gives it (or "YAML only"). Running `--help` with the shipped file also proves the file passes every check.
TEST_F(Operations, PagesHelpAndConfigFilesListExactlyTheDeclaredKeys) {
  const std::string dir = test_dir("PagesHelpAndConfigFilesListExactlyTheDeclaredKeys");
  const std::regex help_row(R"(^  (\w+\.\w+) \((--[\w-]+|YAML only)[^)]*\) )");
  const std::regex doc_row(R"(^\| `(\w+\.[\w*]+)` \| ([^|]*) \|)");
  const std::regex first_flag(R"((--[\w-]+|YAML only))");
  const std::regex yaml_section(R"(^(\w+):\s*$)");
  const std::regex yaml_key(R"(^  (\w+): .*# (--[\w-]+|YAML only))");
  for (const std::string role : {"planner", "sim", "monitor"}) {
    SCOPED_TRACE(role);
    Process help("help-" + role, bin("poinsot-" + role),
                 {"--config", std::string(POINSOT_SOURCE_DIR) + "/config/" + role + ".yaml", "--help"}, dir);
    const auto st = help.wait(20s);
    ASSERT_TRUE(st && st->exited && st->code == 0) << help.stderr_text();
    std::map<std::string, std::string> declared;  // key -> first flag or "YAML only"
    for (const auto& line : lines(help.stdout_text())) {
      std::smatch m;
      if (std::regex_search(line, m, help_row)) declared[m[1]] = m[2];
    }
    ASSERT_GT(declared.size(), 15U) << help.stdout_text();

    std::map<std::string, std::string> documented;
    for (const auto& line : lines(read_file(std::string(POINSOT_SOURCE_DIR) + "/docs/" + role + ".md"))) {
      std::smatch m, f;
      if (!std::regex_search(line, m, doc_row)) continue;
      const std::string cell = m[2];
      std::string flag = std::regex_search(cell, f, first_flag) ? f[1].str() : "";
      if (m[1] == "security.*") {  // one row for the section: its flagged keys named in the flag cell
        for (const auto& [key, kflag] : declared) {
          if (key.starts_with("security.")) documented[key] = kflag;
        }
        continue;
      }
      documented[m[1]] = flag;
    }
    EXPECT_EQ(documented, declared) << "docs/" << role << ".md against --help";

    std::string section;
    std::map<std::string, std::string> in_file;
    std::size_t key_lines = 0;
    for (const auto& line : lines(read_file(std::string(POINSOT_SOURCE_DIR) + "/config/" + role + ".yaml"))) {
      std::smatch m;
      if (std::regex_search(line, m, yaml_section)) section = m[1];
      if (std::regex_search(line, std::regex(R"(^  \w+:)"))) ++key_lines;
      if (std::regex_search(line, m, yaml_key)) in_file[section + "." + m[1].str()] = m[2];
    }
    ASSERT_GT(in_file.size(), 10U);
    EXPECT_EQ(in_file.size(), key_lines) << "every key in config/" << role << ".yaml names its flag or YAML only";
    for (const auto& [key, flag] : in_file) {
      ASSERT_TRUE(declared.contains(key)) << "config/" << role << ".yaml: " << key << " is not declared";
      EXPECT_EQ(flag, declared.at(key)) << "config/" << role << ".yaml: " << key;
    }
  }
}

// A monitor that starts after the planner and the sim still gets their configuration events (transient-local),
// across vendors (Cyclone components, Fast DDS monitor), with the values in force (a flag's, a file's, a default);
// a rejected request raises exactly one request_rejected event with its code, printed once by the monitor.
TEST_F(Operations, LateMonitorPrintsConfigurationAndRejectionEvents) {
  const std::string dir = test_dir("LateMonitorPrintsConfigurationAndRejectionEvents");
  const std::string d = "126";
  Process planner("planner", bin("poinsot-planner"), {"--domain", d, "--watchdog-period", "7.5"}, dir,
                  on("cyclonedds"));
  Process sim("sim", bin("poinsot-sim"), {"--domain", d, "--spacecraft", "sc-ops"}, dir, on("cyclonedds"));
  Console c(126, tp::Backend::cyclonedds);
  ASSERT_TRUE(c.wait_for([&] { return c.last("planner") && c.last("sim"); }, 30s)) << planner.stderr_text();
  ASSERT_TRUE(c.warm_up(request("rejected-1", "bang_bang"), 30s));
  Process monitor("monitor", bin("poinsot-monitor"), {"--domain", d, "--output-dir", ""}, dir, on("fastdds"));
  ASSERT_TRUE(wait_for_text(monitor, "#10 request_rejected", 30s, true)) << monitor.stdout_text();
  ASSERT_TRUE(wait_for_text(monitor, "EVENT info sim/sim-1 #2 activated", 30s, true)) << monitor.stdout_text();
  std::this_thread::sleep_for(500ms);
  const std::string out = monitor.stdout_text();
  EXPECT_EQ(count_of(out,
                     "EVENT info planner/planner-1 #1 configuration: planner: spacecraft=[], "
                     "queue_capacity=10000, dedup_capacity=100000, default_method=auto, status_retention=1000, "
                     "epoch_lead_s=0.5, max_epoch_age_s=1, max_epoch_lead_s=86400, use_sim_time=false, "
                     "worker_threads=1, watchdog_period_s=7.5, inject_delay_ms=0\n"),
            1U)
      << out;
  EXPECT_EQ(count_of(out, "EVENT info planner/planner-1 #1 configuration: common: domain_id=126, transport=cyclonedds"),
            1U)
      << out;
  EXPECT_EQ(count_of(out, "EVENT info sim/sim-1 #1 configuration: sim: spacecraft=sc-ops, time_mode=realtime"), 1U)
      << out;
  EXPECT_EQ(count_of(out,
                     "EVENT warning planner/planner-1 #10 request_rejected: request rejected-1 (sc-1): "
                     "unknown_method: unknown method 'bang_bang'\n"),
            1U)
      << out;
  EXPECT_EQ(count_of(out, "#10 request_rejected"), 1U) << "re-sends are duplicates: " << out;
  // Each component's events are numbered from 1 without a gap: 3 configuration, activated, ...
  std::unique_lock lock(c.m);
  std::map<std::string, std::uint64_t> next;
  for (const auto& e : c.events) {
    if (e.component_name == "monitor") continue;  // it may still be starting
    EXPECT_EQ(e.event_sequence, ++next[e.component_name]) << e.component_name << " " << e.event_name;
  }
  EXPECT_EQ(c.events_of("planner", 1).size(), 3U);
  EXPECT_EQ(c.events_of("sim", 1).size(), 3U);
  lock.unlock();
  EXPECT_EQ(planner.terminate().code, 0);
  EXPECT_EQ(sim.terminate().code, 0);
  EXPECT_EQ(monitor.terminate().code, 0);
}

}  // namespace
}  // namespace poinsot::itest
