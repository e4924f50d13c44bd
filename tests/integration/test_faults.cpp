// Hardening tests (issue 6, items 5 and 6) against real component processes on localhost, each test on its own DDS
// domain (190..199 are reserved here), all with the project's loopback-only configuration (the transport loads
// config/cyclonedds.xml; nothing here overrides it). Cyclone DDS everywhere: a SIGKILLed Cyclone process leaves
// nothing in /dev/shm.
//
//  - BadInputMatrixOverTheBus: this test process is itself a DDS requester (poinsot::transport, Cyclone), so that it
//    can publish what `poinsot request` refuses locally (unknown method, empty id, non-finite epoch) and observe the
//    writer's own refusal of over-long strings (bound_exceeded: nothing is sent). Expected codes: docs/planner.md.
//  - SimKilledMidManeuverFliesProfileAgain: docs/sim.md (transient-local profile; a sim that starts after the
//    epoch flies the rest of the profile from its reference state) and docs/monitor.md (lost liveliness / alive again,
//    deadline missed).
//  - PlannerPoolKeepsEachSpacecraftsOrder{Cyclonedds,Fastdds} (domains 139, 140): worker_threads 2, docs/planner.md
//    "Worker pool".
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "dds_test.hpp"
#include "poinsot/client/requester.hpp"
#include "poinsot/transport/transport.hpp"
#include "poll.hpp"
#include "process.hpp"

namespace poinsot::itest {
namespace {

namespace tp = poinsot::transport;
namespace client = poinsot::client;
using nlohmann::json;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class Faults : public DdsTest {};

tp::ManeuverRequest good_request(const std::string& id, const std::string& spacecraft = "sc-1") {
  tp::ManeuverRequest r;
  r.spacecraft_id = spacecraft;
  r.request_id = id;
  r.requester = "test_faults";
  r.q0 = {1.0, 0.0, 0.0, 0.0};
  r.qT = {0.7071067811865476, 0.0, 0.0, 0.7071067811865476};
  r.T_s = 20.0;
  r.method = "auto";
  return r;
}

struct Case {
  std::string name;
  tp::ManeuverRequest request;
  std::string expected_status;  // "rejected", "ok", or "" for "no status at all"
  std::string expected_code;    // the status' error_code
};

// A DDS requester in this process: writes requests, collects statuses and the planner's heartbeats.
struct Requester {
  explicit Requester(int domain, tp::Backend backend = tp::Backend::cyclonedds) {
    tp::ParticipantOptions po;
    po.domain_id = domain;
    po.name = "test_faults";
    auto p = tp::make_participant(backend, po);
    if (!p) throw std::runtime_error(p.error().message());
    participant = std::move(*p);
    auto sr = participant->create_reader<tp::ManeuverStatus>([this](const tp::ManeuverStatus& s) {
      if (!tp::is_final(s.code)) return;  // `accepted` precedes the answer; the tests count answers
      std::lock_guard lock(m);
      statuses[s.request_id].push_back(s);
    });
    auto hr = participant->create_reader<tp::Heartbeat>([this](const tp::Heartbeat& h) {
      if (h.component_name != "planner") return;
      std::lock_guard lock(m);
      heartbeat = h;
      ++heartbeats;
    });
    auto w = participant->create_writer<tp::ManeuverRequest>();
    if (!sr || !hr || !w) throw std::runtime_error("cannot create endpoints");
    status_reader.emplace(std::move(*sr));
    heartbeat_reader.emplace(std::move(*hr));
    writer.emplace(std::move(*w));
  }
  template <class Pred>
  bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
    return poinsot::test::poll_under(m, pred, timeout, 20ms);
  }
  std::unique_ptr<tp::Participant> participant;
  std::optional<tp::Reader<tp::ManeuverStatus>> status_reader;
  std::optional<tp::Reader<tp::Heartbeat>> heartbeat_reader;
  std::optional<tp::Writer<tp::ManeuverRequest>> writer;
  std::mutex m;
  std::map<std::string, std::vector<tp::ManeuverStatus>> statuses;
  std::optional<tp::Heartbeat> heartbeat;
  int heartbeats = 0;
};

TEST_F(Faults, BadInputMatrixOverTheBus) {
  const std::string dir = test_dir("BadInputMatrixOverTheBus");
  const int domain = 190;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // The planner serves sc-1 and sc-2 only (docs/planner.md: requests for other spacecraft are not answered).
  Process planner("planner", bin("poinsot-planner"),
                  with_domain(domain, {"--spacecraft", "sc-1", "--spacecraft", "sc-2", "--log-level", "debug"}), dir,
                  on("cyclonedds"));
  Requester req(domain);
  ASSERT_TRUE(req.writer->wait_for_matched(1, 20s)) << planner.stderr_text();
  ASSERT_TRUE(req.status_reader->wait_for_matched(1, 20s));
  ASSERT_TRUE(req.wait_for([&] { return req.heartbeat.has_value(); }, 10s)) << "no planner heartbeat";

  // Discovery warm-up, as `poinsot request` does: re-send one good request until it is answered (the planner
  // answers an id once, so the re-sends are duplicates; counted below).
  int warmup_sends = 0;
  {
    const auto end = Clock::now() + 20s;
    while (Clock::now() < end) {
      ASSERT_TRUE(req.writer->write(good_request("warm-up")));
      ++warmup_sends;
      if (req.wait_for([&] { return req.statuses.contains("warm-up"); }, 500ms)) break;
    }
    ASSERT_TRUE(req.wait_for([&] { return req.statuses.contains("warm-up"); }, 1s));
  }

  std::vector<Case> cases;
  const auto add = [&](std::string name, auto mutate, std::string status, std::string code) {
    tp::ManeuverRequest r = good_request("bad-" + name);
    mutate(r);
    cases.push_back({std::move(name), std::move(r), std::move(status), std::move(code)});
  };
  add(
      "nan-q0", [&](tp::ManeuverRequest& r) { r.q0[1] = nan; }, "rejected", "non_finite");
  add(
      "nan-qT",
      [&](tp::ManeuverRequest& r) {
        r.qT = {nan, nan, nan, nan};
      },
      "rejected", "non_finite");
  add(
      "inf-w0", [&](tp::ManeuverRequest& r) { r.w0_rad_s[2] = inf; }, "rejected", "non_finite");
  add(
      "minus-inf-wT", [&](tp::ManeuverRequest& r) { r.wT_rad_s[0] = -inf; }, "rejected", "non_finite");
  add(
      "nan-T", [&](tp::ManeuverRequest& r) { r.T_s = nan; }, "rejected", "non_finite");
  add(
      "inf-T", [&](tp::ManeuverRequest& r) { r.T_s = inf; }, "rejected", "non_finite");
  add(
      "norm-2",
      [&](tp::ManeuverRequest& r) {
        r.q0 = {2.0, 0.0, 0.0, 0.0};
      },
      "rejected", "non_unit_quaternion");
  add(
      "norm-0",
      [&](tp::ManeuverRequest& r) {
        r.qT = {0.0, 0.0, 0.0, 0.0};
      },
      "rejected", "non_unit_quaternion");
  add(
      "norm-2e-3-off",  // beyond the 1e-3 within which a typed quaternion is normalised
      [&](tp::ManeuverRequest& r) {
        r.q0 = {1.002, 0.0, 0.0, 0.0};
      },
      "rejected", "non_unit_quaternion");
  add(
      "T-zero", [&](tp::ManeuverRequest& r) { r.T_s = 0.0; }, "rejected", "bad_duration");
  add(
      "T-negative", [&](tp::ManeuverRequest& r) { r.T_s = -1.0; }, "rejected", "bad_duration");
  add(
      "T-tiny-negative", [&](tp::ManeuverRequest& r) { r.T_s = -1e-300; }, "rejected", "bad_duration");
  add(
      "rate-100",
      [&](tp::ManeuverRequest& r) {
        r.w0_rad_s = {100.0, 0.0, 0.0};
      },
      "rejected", "rate_out_of_bounds");
  add(
      "rate-1e300",
      [&](tp::ManeuverRequest& r) {
        r.wT_rad_s = {0.0, 1e300, 0.0};
      },
      "rejected", "rate_out_of_bounds");
  add(
      "method-unknown", [&](tp::ManeuverRequest& r) { r.method = "bang_bang"; }, "rejected", "unknown_method");
  add(
      "method-max-length", [&](tp::ManeuverRequest& r) { r.method = std::string(tp::kMaxMethodLength, 'x'); },
      "rejected", "unknown_method");
  add(
      "epoch-nan", [&](tp::ManeuverRequest& r) { r.epoch_s = nan; }, "rejected", "bad_request");
  add(
      "epoch-inf", [&](tp::ManeuverRequest& r) { r.epoch_s = inf; }, "rejected", "bad_request");
  add(
      "period-negative", [&](tp::ManeuverRequest& r) { r.sample_period_s = -0.1; }, "rejected", "bad_request");
  add(
      "period-nan", [&](tp::ManeuverRequest& r) { r.sample_period_s = nan; }, "rejected", "bad_request");
  add(
      "period-too-fine", [&](tp::ManeuverRequest& r) { r.sample_period_s = 1e-3; }, "rejected", "bad_sample_time");
  add(
      "empty-id", [&](tp::ManeuverRequest& r) { r.request_id.clear(); }, "rejected", "bad_request");
  add(
      "id-max-length", [&](tp::ManeuverRequest& r) { r.request_id = std::string(tp::kMaxIdLength, 'k'); }, "ok", "");
  add(
      "unknown-spacecraft", [&](tp::ManeuverRequest& r) { r.spacecraft_id = "sc-99"; }, "", "");
  add(
      "good-sc-2", [&](tp::ManeuverRequest& r) { r.spacecraft_id = "sc-2"; }, "ok", "");

  // Over-long strings: refused by the writer itself (bound_exceeded), nothing is sent.
  std::vector<std::pair<std::string, tp::ManeuverRequest>> too_long;
  {
    tp::ManeuverRequest r = good_request(std::string(tp::kMaxIdLength + 1, 'L'));
    too_long.emplace_back("request_id", r);
    r = good_request("bad-long-spacecraft", std::string(tp::kMaxIdLength + 1, 's'));
    too_long.emplace_back("spacecraft_id", r);
    r = good_request("bad-long-requester");
    r.requester = std::string(10000, 'r');
    too_long.emplace_back("requester", r);
    r = good_request("bad-long-method");
    r.method = std::string(tp::kMaxMethodLength + 1, 'm');
    too_long.emplace_back("method", r);
    r = good_request(std::string("bad-nul\0inside", 14));
    too_long.emplace_back("embedded NUL", r);
  }
  for (const auto& [what, r] : too_long) {
    const tp::Status s = req.writer->write(r);
    ASSERT_FALSE(s) << what << " was written";
    EXPECT_EQ(s.error().code(), tp::ErrorCode::bound_exceeded) << what << ": " << s.error().message();
  }

  for (const Case& c : cases) ASSERT_TRUE(req.writer->write(c.request)) << c.name;
  // Duplicates: the same ids again (one rejected, one ok); each must stay answered exactly once.
  ASSERT_TRUE(req.writer->write(cases.front().request));
  ASSERT_TRUE(req.writer->write(good_request("warm-up")));
  // Sentinel: written last, answered last (one worker, arrival order): once it is answered, all are.
  ASSERT_TRUE(req.writer->write(good_request("after-bad")));
  ASSERT_TRUE(req.wait_for([&] { return req.statuses.contains("after-bad"); }, 60s)) << planner.stderr_text();

  // The heartbeat counts them: every sample received (duplicates and the unknown spacecraft included, the refused
  // over-long writes not), every distinct served id answered once. No fixed pause before the checks below: a wrong
  // second status would have been written before the sentinel's (one worker, arrival order), so delivered before it
  // (one reliable writer), and would also show in the heartbeat's answered count.
  int expected_rejected = 0, expected_answered = 2;  // warm-up and after-bad
  for (const Case& c : cases) {
    if (c.expected_status.empty()) continue;
    ++expected_answered;
    if (c.expected_status == "rejected") ++expected_rejected;
  }
  const auto expected_received = static_cast<std::uint64_t>(warmup_sends) + cases.size() + 3;
  const bool counted = req.wait_for(
      [&] {
        return req.heartbeat && req.heartbeat->received == expected_received &&
               req.heartbeat->answered == static_cast<std::uint64_t>(expected_answered) &&
               req.heartbeat->rejected == static_cast<std::uint64_t>(expected_rejected);
      },
      30s);

  {
    std::lock_guard lock(req.m);
    for (const Case& c : cases) {
      const auto it = req.statuses.find(c.request.request_id);
      if (c.expected_status.empty()) {
        EXPECT_TRUE(it == req.statuses.end()) << c.name << " was answered: " << it->second.front().error_code;
        continue;
      }
      ASSERT_TRUE(it != req.statuses.end()) << c.name << " not answered";
      EXPECT_EQ(it->second.size(), 1U) << c.name << " answered more than once";
      EXPECT_EQ(std::string(tp::to_string(it->second.front().code)), c.expected_status) << c.name;
      EXPECT_EQ(it->second.front().error_code, c.expected_code) << c.name << ": " << it->second.front().error_message;
    }
    EXPECT_EQ(req.statuses["warm-up"].size(), 1U);
    EXPECT_EQ(req.statuses["after-bad"].size(), 1U);
    EXPECT_EQ(std::string(tp::to_string(req.statuses["after-bad"].front().code)), "ok");
    for (const auto& [what, r] : too_long) EXPECT_FALSE(req.statuses.contains(r.request_id)) << what;
  }
  EXPECT_TRUE(planner.running());
  {
    std::lock_guard lock(req.m);
    ASSERT_TRUE(req.heartbeat);
    EXPECT_TRUE(counted) << "heartbeat received " << req.heartbeat->received << " (expected " << expected_received
                         << "), answered " << req.heartbeat->answered << " (" << expected_answered << "), rejected "
                         << req.heartbeat->rejected << " (" << expected_rejected << ")";
    EXPECT_EQ(req.heartbeat->failed, 0U);
    EXPECT_EQ(req.heartbeat->lifecycle_state, "active");
  }
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << pl.code;
  const std::string log = planner.stderr_text();
  const std::string duplicates = std::to_string(warmup_sends - 1 + 2);
  EXPECT_NE(
      log.find("received " + std::to_string(expected_received) + ", answered " + std::to_string(expected_answered) +
               " (rejected " + std::to_string(expected_rejected) + ", failed 0), duplicates " + duplicates),
      std::string::npos)
      << log;
  EXPECT_NE(log.find("request bad-unknown-spacecraft for spacecraft sc-99 not served here"), std::string::npos);
  std::printf(
      "bad input: %zu malformed/odd requests + %zu refused at the writer; planner received %llu, answered "
      "%d (rejected %d), %s duplicates ignored, alive throughout\n",
      cases.size(), too_long.size(), static_cast<unsigned long long>(expected_received), expected_answered,
      expected_rejected, duplicates.c_str());
}

// Late-joining status readers, one after the other (up to 30 s), until one receives exactly `expected` from the
// planner's transient-local history; none may ever receive `never` (unless empty). Returns what the last one got.
std::set<std::string> late_joiner_statuses(int domain, tp::Backend backend, const std::set<std::string>& expected,
                                           const std::string& never) {
  std::set<std::string> late;
  const auto give_up = Clock::now() + 30s;
  for (int attempt = 0; Clock::now() < give_up; ++attempt) {
    std::mutex m;
    late.clear();
    tp::ParticipantOptions po;
    po.domain_id = domain;
    po.name = "test_faults-late-" + std::to_string(attempt);
    auto p = tp::make_participant(backend, po);
    EXPECT_TRUE(p.ok()) << p.error().message();
    if (!p) return late;
    auto reader = (*p)->create_reader<tp::ManeuverStatus>([&](const tp::ManeuverStatus& s) {
      std::lock_guard lock(m);
      late.insert(s.request_id);
    });
    EXPECT_TRUE(reader.ok());
    if (!reader || !reader->wait_for_matched(1, 20s)) return late;
    // The history arrives right after the match; then a while longer, so that an extra one would be seen too.
    const auto end = Clock::now() + 10s;
    while (Clock::now() < end) {
      {
        std::lock_guard lock(m);
        if (late.size() >= expected.size()) break;
      }
      std::this_thread::sleep_for(20ms);
    }
    std::this_thread::sleep_for(500ms);
    std::lock_guard lock(m);
    EXPECT_TRUE(never.empty() || !late.contains(never)) << "attempt " << attempt;
    if (late == expected) break;
  }
  return late;
}

// The planner keeps only the newest `status_retention` statuses: with 2, after 5 answers a late-joining reader gets
// exactly the last 2 (the older ones were unregistered), and the first requester still got all 5 — retirement never
// replaces an answer before it is delivered.
TEST_F(Faults, PlannerRetiresOldStatuses) {
  const std::string dir = test_dir("PlannerRetiresOldStatuses");
  const int domain = 189;
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--status-retention", "2"}), dir,
                  on("cyclonedds"));
  Requester req(domain);
  ASSERT_TRUE(req.writer->wait_for_matched(1, 20s)) << planner.stderr_text();
  ASSERT_TRUE(req.status_reader->wait_for_matched(1, 20s));
  constexpr int kRequests = 5;
  // Each request re-sent until answered (discovery warm-up; duplicates are not answered twice), one after another.
  for (int i = 0; i < kRequests; ++i) {
    const std::string id = "retire-" + std::to_string(i);
    const auto end = Clock::now() + 20s;
    while (Clock::now() < end) {
      ASSERT_TRUE(req.writer->write(good_request(id)));
      if (req.wait_for([&] { return req.statuses.contains(id); }, 500ms)) break;
    }
    ASSERT_TRUE(req.wait_for([&] { return req.statuses.contains(id); }, 1s)) << id;
  }
  {
    std::lock_guard lock(req.m);
    for (int i = 0; i < kRequests; ++i) EXPECT_EQ(req.statuses["retire-" + std::to_string(i)].size(), 1U) << i;
  }

  // A retired instance leaves the writer's history once every matched reader has acknowledged its unregister (a
  // late joiner that comes before that still gets it, followed by the unregister). So: late joiners, one after the
  // other, until one sees exactly the newest two; none may ever see the first, retired long before. "Long before":
  // retire-0 is unregistered when retire-2 is answered, tens of ms before the first late joiner. Since every request
  // is two status samples (accepted, then the answer), a late joiner that came at once got retire-0 in 2 of 4 runs
  // (Cyclone; probably the unregistration not yet acknowledged by the first reader, which can take a reliable
  // heartbeat period of 100 ms; not proven). With three heartbeat periods first: 8 of 8 runs passed.
  std::this_thread::sleep_for(300ms);
  const std::set<std::string> late =
      late_joiner_statuses(domain, tp::Backend::cyclonedds, {"retire-3", "retire-4"}, "retire-0");
  EXPECT_EQ(late, (std::set<std::string>{"retire-3", "retire-4"}));
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
}

/// The vendor the tests name ("fastdds" or "cyclonedds") as a transport backend.
tp::Backend backend_of(const std::string& vendor) {
  return vendor == "fastdds" ? tp::Backend::fastdds : tp::Backend::cyclonedds;
}

/// The tests' own requester (the client library, as `poinsot request` uses it) on the planner's domain.
tp::Result<std::unique_ptr<client::Requester>> requester_on(tp::Backend backend, int domain) {
  client::RequesterOptions ro;
  ro.backend = backend;
  ro.participant.domain_id = domain;
  ro.participant.name = "test_faults";
  return client::Requester::create(std::move(ro));
}

// A burst far larger than the retention, from one requester on the planner's vendor: every request is answered
// exactly once (a status is retired only after every reader acknowledged it, so none is replaced unseen), a late
// joiner then gets exactly the newest 2, and the planner exits cleanly. With keep-last 2 and unacknowledged
// retirement, Fast DDS 2.9 wedged the planner here (StatefulWriter::check_acked_status spinning under the writer's
// mutex: no answer, no exit on SIGTERM) or kept every retired status (docs/transport.md).
void retire_under_burst(const std::string& dir, const std::string& vendor, int domain) {
  const tp::Backend backend = backend_of(vendor);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--status-retention", "2"}), dir, on(vendor));
  // The requester is poinsot::client's (as `poinsot request`): probe until answered (a fresh writer's first samples
  // can miss the planner's reader), then the burst at once, collected with re-sends of the same ids.
  auto created = requester_on(backend, domain);
  ASSERT_TRUE(created.ok()) << created.error().message();
  client::Requester& req = **created;
  const auto probe = req.add(good_request("probe"));
  constexpr int kBurst = 300;
  std::vector<client::Requester::Handle> burst;
  burst.reserve(kBurst);
  for (int i = 0; i < kBurst; ++i) burst.push_back(req.add(good_request("burst-" + std::to_string(i))));
  ASSERT_TRUE(req.wait_for_planner(20s)) << planner.stderr_text();
  ASSERT_EQ(req.probe(probe, 1s, Clock::now() + 20s, nullptr), client::Outcome::done) << planner.stderr_text();
  for (auto h : burst) req.send(h);
  const auto all_answered = [&](const client::Requester::View& v) {
    return std::all_of(burst.begin(), burst.end(), [&](auto h) { return v.requests[h].status.has_value(); });
  };
  const bool all = req.collect({1s, true}, Clock::now() + 60s, nullptr, all_answered) == client::Outcome::done;
  req.inspect([&](const client::Requester::View& v) {
    int answered = 0;
    for (int i = 0; i < kBurst; ++i) {
      const client::Tracked& t = v.requests[burst[static_cast<std::size_t>(i)]];
      if (!t.status) continue;
      ++answered;
      EXPECT_EQ(t.statuses, 1) << i;  // exactly one answer per id, re-sends included
    }
    EXPECT_TRUE(all) << answered << " of " << kBurst << " answered";
    std::printf("retirement under a burst (%s): %d of %d answered, retention 2\n", vendor.c_str(), answered, kBurst);
  });
  // No `never` here: right after the burst, retirement may still wait for acknowledgements (a late joiner that
  // comes first gets more than 2); what matters is that it converges to exactly the newest 2.
  const std::set<std::string> newest{"burst-" + std::to_string(kBurst - 2), "burst-" + std::to_string(kBurst - 1)};
  EXPECT_EQ(late_joiner_statuses(domain, backend, newest, ""), newest);
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0) << "planner did not exit cleanly on SIGTERM";
}

TEST_F(Faults, PlannerRetiresUnderBurstFastdds) {
  retire_under_burst(test_dir("PlannerRetiresUnderBurstFastdds"), "fastdds", 222);
}

TEST_F(Faults, PlannerRetiresUnderBurstCyclonedds) {
  retire_under_burst(test_dir("PlannerRetiresUnderBurstCyclonedds"), "cyclonedds", 223);
}

// A planner with two workers (worker_threads 2) and a fleet: 60 spacecraft, 6 requests each, written as fast as the
// requester can (the paper's manoeuvre, alternately auto and quasi_optimal). Every request is answered
// exactly once, ok, and each spacecraft's answers reach the requester in its request order (checked among the requests
// written once: a re-sent one may legitimately be answered after a later one); the shutdown line counts them all.
void pool_keeps_each_spacecrafts_order(const std::string& dir, const std::string& vendor, int domain) {
  const tp::Backend backend = backend_of(vendor);
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {"--worker-threads", "2"}), dir, on(vendor));
  auto created = requester_on(backend, domain);
  ASSERT_TRUE(created.ok()) << created.error().message();
  client::Requester& req = **created;
  constexpr int kSpacecraft = 60;
  constexpr int kRounds = 6;
  const auto sc_of = [](int s) { return "pool-" + std::to_string(s); };
  // Pairs back to back, spacecraft after spacecraft: a slow auto (about 15 times quasi_optimal's solve) then a fast
  // quasi_optimal of the same spacecraft, so that a planner splitting one spacecraft over two workers would let the
  // second overtake the first.
  std::vector<client::Requester::Handle> all;
  for (int pair = 0; pair < kRounds / 2; ++pair) {
    for (int s = 0; s < kSpacecraft; ++s) {
      for (int k = 2 * pair; k < 2 * pair + 2; ++k) {
        tp::ManeuverRequest r = good_request(sc_of(s) + "-" + std::to_string(k), sc_of(s));
        // The paper's manoeuvre (6.6)-(6.7), T = 60 s: quasi_optimal's closed form, or auto (eigenaxis no, regular
        // precession no: quasi_optimal and optimal, the lower J wins).
        r.q0 = {0.79509256194387445, 0.2980972113136322, -0.39749628143968069, 0.34779674637665642};
        r.w0_rad_s = {0.0045649999999999996, -0.00398, -0.0050000000000000001};
        r.qT = {0.84436290552569382, 0.39839012480118052, -0.32601353643525854, 0.14849837135162386};
        r.wT_rad_s = {0.0, 0.0, -0.0098333333333333328};
        r.T_s = 60.0;
        r.method = k % 2 == 0 ? "auto" : "quasi_optimal";
        all.push_back(req.add(std::move(r)));
      }
    }
  }
  ASSERT_TRUE(req.wait_for_planner(20s)) << planner.stderr_text();
  ASSERT_EQ(req.probe(all.front(), 1s, Clock::now() + 20s, nullptr), client::Outcome::done) << planner.stderr_text();
  for (std::size_t i = 1; i < all.size(); ++i) req.send(all[i]);
  const auto answered_all = [&](const client::Requester::View& v) {
    return std::all_of(all.begin(), all.end(), [&](auto h) { return v.requests[h].status.has_value(); });
  };
  // Re-sent after 5 s unanswered: the order check wants requests written once, and under ASan the queue of 360
  // (half of them auto: quasi_optimal and optimal) takes close to a second to drain, so with 1 s the last ones
  // were re-sent (280 of 360 written once in one CI run).
  const bool done = req.collect({5s, false}, Clock::now() + 90s, nullptr, answered_all) == client::Outcome::done;
  int answered = 0, once = 0, out_of_order = 0;
  req.inspect([&](const client::Requester::View& v) {
    std::map<std::string, std::pair<int, Clock::time_point>> last;  // spacecraft -> (round, status time) sent once
    for (std::size_t i = 0; i < all.size(); ++i) {
      const client::Tracked& t = v.requests[all[i]];
      if (!t.status) continue;
      ++answered;
      EXPECT_EQ(t.statuses, 1) << t.request.request_id;
      EXPECT_EQ(t.status->code, tp::StatusCode::ok) << t.request.request_id << ": " << t.status->error_message;
      EXPECT_GT(t.status->solve_time_us, 0.0) << t.request.request_id;
      if (t.sends != 1) continue;
      ++once;
      const std::string& id = t.request.request_id;
      const int round = std::stoi(id.substr(id.rfind('-') + 1));  // all[] holds each spacecraft's rounds in order
      auto [it, fresh] = last.try_emplace(t.request.spacecraft_id, round, t.status_at);
      if (!fresh) {
        if (t.status_at < it->second.second) {
          ++out_of_order;
          ADD_FAILURE() << t.request.request_id << " answered before round " << it->second.first << " of "
                        << t.request.spacecraft_id;
        }
        it->second = {round, t.status_at};
      }
    }
  });
  EXPECT_TRUE(done) << answered << " of " << all.size() << " answered";
  EXPECT_EQ(answered, static_cast<int>(all.size()));
  EXPECT_EQ(out_of_order, 0);
  // Most requests were written once (a re-send is rare once the probe was answered): the order check saw them.
  EXPECT_GT(once, static_cast<int>(all.size()) * 9 / 10) << once;
  std::printf("worker pool (%s, 2 workers): %d of %zu answered once each, %d written once, in order\n", vendor.c_str(),
              answered, all.size(), once);
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  const std::string log = planner.stderr_text();
  EXPECT_NE(log.find("2 worker(s)"), std::string::npos) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(received (\d+), answered (\d+) \(rejected 0, failed 0\))")))
      << log;
  EXPECT_EQ(std::stoi(m[2]), kSpacecraft * kRounds) << log;  // each id once, whatever was re-sent
}

TEST_F(Faults, PlannerPoolKeepsEachSpacecraftsOrderCyclonedds) {
  pool_keeps_each_spacecrafts_order(test_dir("PlannerPoolKeepsEachSpacecraftsOrderCyclonedds"), "cyclonedds", 139);
}

TEST_F(Faults, PlannerPoolKeepsEachSpacecraftsOrderFastdds) {
  pool_keeps_each_spacecrafts_order(test_dir("PlannerPoolKeepsEachSpacecraftsOrderFastdds"), "fastdds", 140);
}

const std::string kPaperRequest =
    R"({"id":"paper-6.6-6.7","q0":[0.79509256194387445,0.2980972113136322,-0.39749628143968069,0.34779674637665642],)"
    R"("w0_rad_s":[0.0045649999999999996,-0.00398,-0.0050000000000000001],)"
    R"("qT":[0.84436290552569382,0.39839012480118052,-0.32601353643525854,0.14849837135162386],)"
    R"("wT_rad_s":[0,0,-0.0098333333333333328],"T_s":60,"method":"auto"})";

double since_s(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The sim is SIGKILLed a quarter into the paper manoeuvre (scaled time, 4x: 60 s in 15 s wall) and started again:
// the new sim gets the current profile (transient-local), flies the rest of it to completion (its clock starts at
// UNIX time, past the epoch: it joins part-way, from the profile's reference state, docs/sim.md) and reports the
// terminal error; the monitor raises "lost liveliness" for the dead sim, "alive again" for the new one, counts the
// deadline misses, and still passes the flight.
TEST_F(Faults, SimKilledMidManeuverFliesProfileAgain) {
  const std::string dir = test_dir("SimKilledMidManeuverFliesProfileAgain");
  const int domain = 191;
  constexpr double kTerminalBoundArcsec = 1e-3;  // as in test_components.cpp
  // Scaled time, 4x: 60 s in 15 s wall, so that the kill at a quarter (~4 s wall) leaves ~11 s of margin on a loaded
  // machine (at 10x, a test process starved for a few seconds once killed a sim that had already finished).
  const std::vector<std::string> sim_args = {"--time-mode", "scaled", "--time-scale", "4", "--exit-after", "1"};
  Process planner("planner", bin("poinsot-planner"), with_domain(domain, {}), dir, on("cyclonedds"));
  Process monitor("monitor", bin("poinsot-monitor"),
                  with_domain(domain, {"--exit-after", "1", "--timeout", "90", "--output-dir", dir, "--summary",
                                       dir + "/monitor-summary.json", "--bound", "0.001"}),
                  dir, on("cyclonedds"));
  auto sim_a =
      std::make_unique<Process>("sim-a", bin("poinsot-sim"), with_domain(domain, sim_args), dir, on("cyclonedds"));
  {
    Process request("request", bin("poinsot"),
                    with_domain(domain, {"request", "--json", kPaperRequest, "--timeout", "30", "--summary",
                                         dir + "/request-summary.json"}),
                    dir, on("cyclonedds"));
    const auto ex = request.wait(40s);
    ASSERT_TRUE(ex && ex->exited);
    ASSERT_EQ(ex->code, 0) << request.stdout_text() << request.stderr_text();
  }
  const json rs = json::parse(read_file(dir + "/request-summary.json"));
  // Mid-manoeuvre: the monitor has seen a quarter of the flight (its second progress line, 25 %: t = 15 s of 60).
  ASSERT_TRUE(wait_for_count(monitor, "paper-6.6-6.7 flying: t =", 2, 60s))
      << monitor.stdout_text() << sim_a->stderr_text();
  ASSERT_TRUE(sim_a->running());
  const ExitStatus killed = sim_a->kill9();
  const auto t_kill = Clock::now();
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.code, SIGKILL);
  ASSERT_EQ(sim_a->stderr_text().find("complete at t"), std::string::npos) << "sim A finished before it was killed";

  ASSERT_TRUE(wait_for_text(monitor, "ALARM: lost liveliness: sim/", 30s, true)) << monitor.stdout_text();
  const double detect_s = since_s(t_kill);
  const auto t_restart = Clock::now();
  Process sim_b("sim-b", bin("poinsot-sim"), with_domain(domain, sim_args), dir, on("cyclonedds"));
  ASSERT_TRUE(wait_for_text(sim_b, "flying paper-6.6-6.7", 30s, false)) << sim_b.stderr_text();
  const double pickup_s = since_s(t_restart);

  const auto sim_exit = sim_b.wait(60s);
  ASSERT_TRUE(sim_exit && sim_exit->exited);
  EXPECT_EQ(sim_exit->code, 0) << sim_b.stderr_text();
  const double recover_s = since_s(t_kill);
  const auto reports = json_lines(sim_b.stdout_text());
  ASSERT_EQ(reports.size(), 1U) << sim_b.stderr_text();
  EXPECT_EQ(reports[0]["request_id"], "paper-6.6-6.7");
  EXPECT_LT(reports[0]["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  EXPECT_LT(reports[0]["terminal_rate_error_rad_s"].get<double>(), 1e-9);
  // The rest of the 60 s at 100 Hz: sim B's clock is UNIX time, some seconds past the epoch (the mission clock never
  // goes back to it), so fewer steps than the whole manoeuvre, but most of it.
  EXPECT_GT(reports[0]["steps"].get<int>(), 3000);
  EXPECT_LT(reports[0]["steps"].get<int>(), 6000);

  const auto mon_exit = monitor.wait(60s);
  ASSERT_TRUE(mon_exit && mon_exit->exited) << monitor.stdout_text();
  EXPECT_EQ(mon_exit->code, 0) << monitor.stdout_text();
  const json ms = json::parse(read_file(dir + "/monitor-summary.json"), nullptr, false);
  ASSERT_FALSE(ms.is_discarded());
  EXPECT_EQ(ms["counts"]["liveliness_lost"].get<int>(), 1);
  EXPECT_GE(ms["counts"]["deadline_missed"].get<int>(), 1);  // telemetry 1 s / heartbeat 2 s silent during the gap
  EXPECT_EQ(ms["counts"]["missing_status"].get<int>(), 0);
  ASSERT_EQ(ms["verdicts"].size(), 1U) << ms.dump();
  const json& v = ms["verdicts"][0];
  EXPECT_TRUE(v["pass"].get<bool>()) << v.dump();
  EXPECT_LT(v["terminal_attitude_error_arcsec"].get<double>(), kTerminalBoundArcsec);
  // Checked only at the end: the monitor does not flush stdout after "alive again" (it shows up with its next line).
  EXPECT_NE(monitor.stdout_text().find("sim/sim-1 alive again"), std::string::npos) << monitor.stdout_text();
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
  // One answer; any further samples were the requester's probe arriving twice (tools/request.cpp).
  EXPECT_TRUE(std::regex_search(planner.stderr_text(),
                                std::regex(R"(received \d+, answered 1 \(rejected 0, failed 0\), duplicates \d+)")))
      << planner.stderr_text();
  std::printf(
      "sim fault: requests sent %d answered %d lost %d; kill -> monitor alarm %.2f s; restart -> profile "
      "picked up %.2f s; kill -> flight complete %.2f s; terminal error "
      "%.3g arcsec (sim), %.3g arcsec (monitor); monitor deadline misses %d\n",
      rs["sent"].get<int>(), rs["ok"].get<int>(), rs["timeout"].get<int>(), detect_s, pickup_s, recover_s,
      reports[0]["terminal_attitude_error_arcsec"].get<double>(), v["terminal_attitude_error_arcsec"].get<double>(),
      ms["counts"]["deadline_missed"].get<int>());
}

// Whether this build runs under AddressSanitizer, whose quarantine keeps freed memory resident.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
constexpr bool kAddressSanitizer = false;
#endif

// Resident memory of a process [kB] (VmRSS), 0 when it cannot be read.
long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

// A requester that stays alive (a ground station connected for days) and a planner: every request is its own
// instance of the request topic, and a reader keeps an instance as long as a writer has it registered, so the
// planner's (and the sim's and the monitor's) request reader used to grow by one instance per request ever sent
// (Cyclone: 3 kB per request with the status writer's history, below). client::Requester now ends each request's
// instance once its answer has arrived (docs/planner.md "Limits"). Shown here on real processes: a steady stream of
// kTotal requests (500 per second, one requester), an observer in this process reading the request topic with the
// planner's vendor and QoS (holds_instance: what the planner's reader holds), and the planner's RSS growth between
// request kFrom and kTotal, with status retention and de-duplication set small so that they plateau first (the
// planner's cancellable-profile list, up to 10,000 entries of about 0.3 kB, still grows over the measured span).
void live_requester_ends_its_requests(const std::string& dir, const std::string& vendor, int domain) {
  const tp::Backend backend = backend_of(vendor);
  Process planner("planner", bin("poinsot-planner"),
                  with_domain(domain, {"--status-retention", "500", "--dedup-capacity", "500"}), dir, on(vendor));
  tp::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "observer";
  auto observer_participant = tp::make_participant(backend, po);
  ASSERT_TRUE(observer_participant.ok()) << observer_participant.error().message();
  std::atomic<int> observed{0};
  auto observer = (*observer_participant)->create_reader<tp::ManeuverRequest>([&](const tp::ManeuverRequest&) {
    observed.fetch_add(1, std::memory_order_relaxed);
  });
  ASSERT_TRUE(observer.ok()) << observer.error().message();

  auto created = requester_on(backend, domain);
  ASSERT_TRUE(created.ok()) << created.error().message();
  client::Requester& req = **created;
  constexpr int kSpacecraft = 50;
  constexpr int kFrom = 2000;
  constexpr int kTotal = 6000;
  std::vector<client::Requester::Handle> all;
  all.reserve(kTotal);
  for (int i = 0; i < kTotal; ++i) {
    const std::string sc = "live-" + std::to_string(i % kSpacecraft);
    all.push_back(req.add(good_request(sc + "-" + std::to_string(i / kSpacecraft), sc)));
  }
  ASSERT_TRUE(req.wait_for_planner(20s)) << planner.stderr_text();
  ASSERT_TRUE(observer->wait_for_matched(1, 20s));
  ASSERT_EQ(req.probe(all.front(), 1s, Clock::now() + 20s, nullptr), client::Outcome::done) << planner.stderr_text();

  const client::ResendPolicy policy{1s, false};
  const auto answered = [&] {
    return req.inspect([&](const client::Requester::View& v) {
      return static_cast<int>(std::count_if(all.begin(), all.end(), [&](auto h) { return v.requests[h].status; }));
    });
  };
  const auto held = [&](int from, int to) {
    int n = 0;
    req.inspect([&](const client::Requester::View& v) {
      for (int i = from; i < to; ++i) {
        if (observer->holds_instance(v.requests[all[static_cast<std::size_t>(i)]].request)) ++n;
      }
    });
    return n;
  };
  long rss_from_kb = 0;
  int held_at_from = -1;
  std::size_t next = 1;
  const auto start = Clock::now();
  const auto deadline = start + 60s;
  while (Clock::now() < deadline) {
    const auto now = Clock::now();
    // 500 requests per second, due times from the start (a late loop catches up).
    while (next < all.size() && start + std::chrono::microseconds(2000 * next) <= now) req.send(all[next++]);
    req.resend_due(policy, now);
    if (held_at_from < 0 && answered() >= kFrom) {
      rss_from_kb = rss_kb(planner.pid());
      held_at_from = held(0, kFrom);
    }
    if (next == all.size() && req.outstanding() == 0) break;
    std::this_thread::sleep_for(2ms);
  }
  const long rss_to_kb = rss_kb(planner.pid());
  const int answered_n = answered();
  const int held_at_end = held(0, kTotal);
  // Once the stream stops, the last answers' instances end too.
  req.end_answered(10s);
  const int held_after = held(0, kTotal);
  const client::Counters c = req.counters();
  const double per_request_b =
      static_cast<double>(rss_to_kb - rss_from_kb) * 1024.0 / static_cast<double>(kTotal - kFrom);
  std::printf(
      "live requester (%s): %d of %d answered, %llu instances ended (%llu refused); observer holds %d of the first %d "
      "at request %d, %d of %d at the end, %d after the last acknowledgements; planner RSS %ld -> %ld kB between "
      "request %d and %d: %.0f bytes per request\n",
      vendor.c_str(), answered_n, kTotal, static_cast<unsigned long long>(c.ended),
      static_cast<unsigned long long>(c.end_errors), held_at_from, kFrom, kFrom, held_at_end, kTotal, held_after,
      rss_from_kb, rss_to_kb, kFrom, kTotal, per_request_b);
  EXPECT_EQ(answered_n, kTotal);
  EXPECT_EQ(c.end_errors, 0u);
  // Before: the observer held every instance (2000 of 2000, 6000 of 6000). While the stream runs, Fast DDS holds
  // the instances of the last second or two (a writer ends its answered instances when off duty, about 250 here);
  // Cyclone none. Once the stream stops, none on either.
  EXPECT_LT(held_at_from, kFrom / 2);
  EXPECT_LT(held_at_end, kTotal / 4);
  EXPECT_EQ(held_after, 0);
  EXPECT_EQ(c.ended, static_cast<std::uint64_t>(kTotal));
  // Before: Cyclone 2.9 kB per request (its status writer kept every status it wrote), Fast DDS 0.76 kB. What
  // remains: the cancellable-profile list (bounded, 10,000), Cyclone 0.10.2's leak of one key entry per instance a
  // writer unregisters (about 0.3 kB per retired status; docs/planner.md "Limits"), allocator noise. Not under
  // ASan, whose quarantine keeps freed memory resident (measured in CI: 6.8 kB Fast DDS, 50 kB Cyclone per request):
  // there the instance counts above are the proof.
  if (!kAddressSanitizer) {
    EXPECT_LT(per_request_b, 1500.0) << "planner RSS " << rss_from_kb << " -> " << rss_to_kb << " kB";
  }
  const ExitStatus pl = planner.terminate();
  EXPECT_TRUE(pl.exited && pl.code == 0);
}

TEST_F(Faults, LiveRequesterEndsItsRequestsFastdds) {
  live_requester_ends_its_requests(test_dir("LiveRequesterEndsItsRequestsFastdds"), "fastdds", 141);
}

TEST_F(Faults, LiveRequesterEndsItsRequestsCyclonedds) {
  live_requester_ends_its_requests(test_dir("LiveRequesterEndsItsRequestsCyclonedds"), "cyclonedds", 142);
}

}  // namespace
}  // namespace poinsot::itest
