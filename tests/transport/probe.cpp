// poinsot-transport-probe: a test-only process that publishes or receives one topic on a chosen backend and reports
// on stdout as JSON lines, so tests can put two real processes (and two vendors) on either side of the wire.
//
//   --backend fastdds|cyclonedds  --domain D  --topic maneuver_request|...  --mode publish|receive
//   --count N            publish: messages make_sample<T>(0..N-1); receive: exit 0 after N valid samples
//   --wait-matched K     publish: wait for K matched readers before writing (0 = write at once)
//   --linger-until-unmatched  publish: after writing, stay until the reader that matched has gone; with
//                        --until-event, stay until SIGTERM (so the peer still sees this writer); receive:
//                        stay until SIGTERM
//   --until-event KIND   exit 0 once this event was reported (e.g. requested_incompatible_qos)
//   --reliability reliable|best_effort, --durability volatile|transient_local, --deadline-ms T
//                        override the table's QoS (to provoke incompatible QoS)
//   --interval-ms T      publish: pause between writes (default 10; 0 = burst)
//   --timeout-ms T       give up (exit 2) after T ms
//   --unregister-first K publish: after writing, unregister the instances of samples 0..K-1
//   --settle-ms T        receive: after the N samples, go on receiving T ms (an unexpected extra one is reported)
// Output lines: {"kind":"ready"|"written"|"sample"|"event"|"summary", ...}. SIGINT/SIGTERM end it cleanly.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "poinsot/transport/transport.hpp"
#include "support/samples.hpp"

namespace pt = poinsot::transport;
using namespace std::chrono_literals;

namespace {

std::atomic<bool> g_stop{false};
std::mutex g_out_mutex;

const auto g_start = std::chrono::steady_clock::now();

// Every line carries t_ms since the process started, for the timing figures in the test logs.
void emit(nlohmann::json j) {
  j["t_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - g_start).count();
  std::lock_guard lock(g_out_mutex);
  std::cout << j.dump() << '\n' << std::flush;
}

struct Args {
  pt::Backend backend = pt::Backend::fastdds;
  int domain = 0;
  pt::TopicId topic = pt::TopicId::heartbeat;
  std::string mode = "receive";
  int count = 1;
  int wait_matched = 0;
  bool linger = false;
  std::string until_event;
  std::string reliability;
  std::string durability;
  int deadline_ms = 0;
  int interval_ms = 10;
  int timeout_ms = 15000;
  int unregister_first = 0;
  int settle_ms = 0;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "poinsot-transport-probe: " << why << '\n';
  std::exit(64);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage("missing value for " + k);
      return argv[++i];
    };
    if (k == "--backend") {
      auto b = pt::backend_from_string(next());
      if (!b) usage(b.error().message());
      a.backend = *b;
    } else if (k == "--domain") {
      a.domain = std::stoi(next());
    } else if (k == "--topic") {
      auto t = pt::topic_from_string(next());
      if (!t) usage("unknown topic");
      a.topic = *t;
    } else if (k == "--mode") {
      a.mode = next();
    } else if (k == "--count") {
      a.count = std::stoi(next());
    } else if (k == "--wait-matched") {
      a.wait_matched = std::stoi(next());
    } else if (k == "--linger-until-unmatched") {
      a.linger = true;
    } else if (k == "--until-event") {
      a.until_event = next();
    } else if (k == "--reliability") {
      a.reliability = next();
    } else if (k == "--durability") {
      a.durability = next();
    } else if (k == "--deadline-ms") {
      a.deadline_ms = std::stoi(next());
    } else if (k == "--interval-ms") {
      a.interval_ms = std::stoi(next());
    } else if (k == "--timeout-ms") {
      a.timeout_ms = std::stoi(next());
    } else if (k == "--unregister-first") {
      a.unregister_first = std::stoi(next());
    } else if (k == "--settle-ms") {
      a.settle_ms = std::stoi(next());
    } else {
      usage("unknown option " + k);
    }
  }
  return a;
}

struct Progress {
  std::atomic<int> received{0};
  std::atomic<bool> event_seen{false};
};

template <class T>
int run(const Args& a, pt::Participant& p, Progress& progress) {
  pt::EndpointOptions opts;
  if (!a.reliability.empty() || !a.durability.empty() || a.deadline_ms > 0) {
    pt::QosSpec q = pt::topic_spec(a.topic).qos;
    if (!a.reliability.empty()) {
      q.reliability = a.reliability == "reliable" ? pt::Reliability::reliable : pt::Reliability::best_effort;
    }
    if (!a.durability.empty()) {
      q.durability =
          a.durability == "transient_local" ? pt::Durability::transient_local : pt::Durability::volatile_durability;
    }
    if (a.deadline_ms > 0) q.deadline = std::chrono::milliseconds(a.deadline_ms);
    opts.qos = q;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(a.timeout_ms);
  auto expired = [&] { return g_stop || std::chrono::steady_clock::now() >= deadline; };
  auto goal = [&](bool samples_done) { return a.until_event.empty() ? samples_done : progress.event_seen.load(); };

  if (a.mode == "publish") {
    auto w = p.create_writer<T>(a.topic, opts);
    if (!w) {
      emit({{"kind", "error"}, {"message", w.error().message()}});
      return 1;
    }
    emit({{"kind", "ready"}});
    while (w->matched_count() < a.wait_matched && !expired()) std::this_thread::sleep_for(5ms);
    if (w->matched_count() < a.wait_matched) return 2;
    // A match is seen by the writer first; give the reader's side time to match too (matters for best-effort).
    if (a.wait_matched > 0) std::this_thread::sleep_for(300ms);
    for (int i = 0; i < a.count; ++i) {
      if (pt::Status s = w->write(poinsot::transport::testing::make_sample<T>(i)); !s) {
        emit({{"kind", "error"}, {"message", s.error().message()}});
        return 1;
      }
      if (a.interval_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(a.interval_ms));
    }
    for (int i = 0; i < a.unregister_first; ++i) {
      if (pt::Status s = w->unregister_instance(poinsot::transport::testing::make_sample<T>(i)); !s) {
        emit({{"kind", "error"}, {"message", s.error().message()}});
        return 1;
      }
    }
    emit({{"kind", "written"}, {"count", a.count}, {"unregistered", a.unregister_first}});
    bool was_matched = a.wait_matched > 0 || w->matched_count() > 0;  // the reader may be gone already
    while (!expired()) {
      const int m = w->matched_count();
      was_matched = was_matched || m > 0;
      if (a.until_event.empty() && !a.linger) break;
      if (a.until_event.empty() && a.linger && was_matched && m == 0) break;
      if (!a.until_event.empty() && !a.linger && goal(true)) break;  // with linger: stay until told to stop
      std::this_thread::sleep_for(10ms);
    }
    return (a.until_event.empty() || goal(true)) ? 0 : 2;
  }

  auto r = p.create_reader<T>(
      a.topic,
      [&](const T& msg) {
        emit({{"kind", "sample"}, {"data", poinsot::transport::testing::to_json(msg)}});
        ++progress.received;
      },
      opts);
  if (!r) {
    emit({{"kind", "error"}, {"message", r.error().message()}});
    return 1;
  }
  emit({{"kind", "ready"}});
  // With --linger-until-unmatched a reader stays until SIGTERM, so its peer can still discover it.
  while (!expired() && (a.linger || !goal(progress.received >= a.count))) std::this_thread::sleep_for(5ms);
  // Anything more than expected must show up in the output: keep receiving a while after the goal.
  if (a.settle_ms > 0 && !g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(a.settle_ms));
  return goal(progress.received >= a.count) ? 0 : 2;
}

}  // namespace

int run(int argc, char** argv) {
  const Args a = parse(argc, argv);
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });

  Progress progress;
  pt::ParticipantOptions po;
  po.domain_id = a.domain;
  po.name = "poinsot-transport-probe";
  po.on_event = [&](const pt::Event& e) {
    emit({{"kind", "event"},
          {"event", std::string(pt::to_string(e.kind))},
          {"topic", std::string(pt::to_string(e.topic))},
          {"total", e.total_count},
          {"change", e.count_change},
          {"detail", e.detail}});
    if (!a.until_event.empty() && pt::to_string(e.kind) == a.until_event) progress.event_seen = true;
  };
  auto p = pt::make_participant(a.backend, po);
  if (!p) {
    emit({{"kind", "error"}, {"message", p.error().message()}});
    return 1;
  }
  const int rc = pt::visit_topic(
      a.topic, [&]<class T>(std::type_identity<T>) { return run<T>(a, **p, progress); }, 1);
  nlohmann::json events;
  for (std::size_t k = 0; k < pt::kEventKindCount; ++k) {
    const auto kind = static_cast<pt::EventKind>(k);
    events[std::string(pt::to_string(kind))] = (*p)->events().count(kind);
  }
  emit({{"kind", "summary"}, {"rc", rc}, {"received", progress.received.load()}, {"events", events}});
  p->reset();  // participant deleted before exit: no /dev/shm leftovers
  return rc;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. a malformed number on the command line: a reason, not an abort
    std::cerr << "poinsot-transport-probe: " << e.what() << '\n';
    return 64;
  }
}
