// bench_raw_pingpong: raw DDS round trips, the baseline next to the request -> status latency through the planner
// (bench/run_bus_bench.sh, bench/README.md). Two processes: `pong` echoes every sample of "poinsot_bench/raw_ping"
// on "poinsot_bench/raw_pong"; `ping` writes one sample, waits for its echo, and repeats. Either side can be
// Fast DDS or Cyclone DDS (mixed pairs interoperate: same @final type, XCDR1). Samples are exactly as large on the
// wire as a serialized ManeuverRequest unless --payload-length says otherwise.
//
// Only the project's loopback-only configurations are used (config/fastdds_profiles.xml, config/cyclonedds.xml),
// loaded before the participant is created; the user's FASTRTPS_DEFAULT_PROFILES_FILE / CYCLONEDDS_URI are
// removed from the environment first, so no vendor default can open another interface.
//
// ping prints one JSON line: round-trip time median / p90 / p99 / max / mean in microseconds, from just before
// write() to the echo's arrival in the reader listener (a middleware thread), after a warm-up.
// Exit status: 0 when every round trip was measured (ping) or the stop sample came (pong); 1 on a DDS error, no
// match, a failed warm-up or more lost round trips than --max-timeouts; 2 on a command-line error or an exception;
// 130 when interrupted (SIGINT/SIGTERM; the participant is still deleted).
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bus.hpp"

namespace {

using poinsot::bench::BusOptions;
using poinsot::bench::RawBus;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t kStopSeq = 0xFFFFFFFFU;  // ping -> pong: leave now
constexpr const char* kPingTopic = "poinsot_bench/raw_ping";
constexpr const char* kPongTopic = "poinsot_bench/raw_pong";

struct Args {
  std::string vendor;
  std::string role;
  int domain_id = -1;
  std::string config_dir;
  int round_trips = 10000;
  int warmup = 1000;
  int payload_length = -1;  ///< octets in RawSample::payload; -1 = a sample as large as a ManeuverRequest
  double wait_match_s = 20.0;
  double rtt_timeout_s = 1.0;
  int max_timeouts = 10;
  double max_seconds = 300.0;  ///< pong: leave after this long even without the stop sample
  double pause_ms = 0.0;       ///< ping: idle time between measured round trips (0 = back to back)
};

std::string default_config_dir() {
  const char* dir = std::getenv("POINSOT_CONFIG_DIR");  // NOLINT(concurrency-mt-unsafe): before any thread
  return (dir != nullptr && *dir != '\0') ? dir : POINSOT_SOURCE_CONFIG_DIR;
}

bool signalled() {
  sigset_t pending;
  sigpending(&pending);
  return sigismember(&pending, SIGINT) == 1 || sigismember(&pending, SIGTERM) == 1;
}

std::unique_ptr<RawBus> make_bus(const std::string& vendor, const BusOptions& o) {
  return vendor == "fastdds" ? poinsot::bench::make_fastdds_bus(o) : poinsot::bench::make_cyclonedds_bus(o);
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(sorted.size() - 1)));
  return sorted[std::min(i, sorted.size() - 1)];
}

// Waits until both our writer and our reader have matched the other side; false after `timeout_s`.
bool wait_matched(const RawBus& bus, double timeout_s) {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (bus.writer_matched() < 1 || bus.reader_matched() < 1) {
    if (Clock::now() >= deadline || signalled()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int run_pong(const Args& a) {
  std::mutex m;
  std::condition_variable cv;
  bool stop = false;
  std::atomic<RawBus*> bus_ptr{nullptr};
  std::atomic<std::uint64_t> echoed{0};
  BusOptions o{a.domain_id, a.config_dir, kPongTopic, kPingTopic, {}};
  o.on_sample = [&](std::uint32_t seq, std::size_t length) {
    if (seq == kStopSeq) {
      std::lock_guard lock(m);
      stop = true;
      cv.notify_one();
      return;
    }
    RawBus* bus = bus_ptr.load();
    if (bus == nullptr) return;  // before construction finished; ping re-sends during its warm-up
    // One echo buffer per listener thread, resized only when the length changes.
    thread_local std::vector<std::uint8_t> echo;
    if (echo.size() != length) echo.assign(length, 0x5A);
    if (bus->write(seq, echo)) echoed.fetch_add(1);
  };
  std::unique_ptr<RawBus> bus = make_bus(a.vendor, o);
  if (!bus) return 1;
  bus_ptr.store(bus.get());
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.max_seconds));
  bool interrupted = false;
  {
    std::unique_lock lock(m);
    while (!stop) {
      if (Clock::now() >= deadline) {
        std::cerr << "bench_raw_pingpong pong: no stop sample within " << a.max_seconds << " s, leaving\n";
        break;
      }
      cv.wait_for(lock, std::chrono::milliseconds(50));
      if (signalled()) {
        interrupted = true;
        break;
      }
    }
  }
  bus_ptr.store(nullptr);
  bus.reset();  // participant deleted before exit (Fast DDS /dev/shm files)
  std::cerr << "bench_raw_pingpong pong (" << a.vendor << "): echoed " << echoed.load() << " samples\n";
  return interrupted ? 130 : 0;
}

int run_ping(const Args& a) {
  std::size_t length = 0;
  const std::size_t request_bytes = poinsot::bench::maneuver_request_wire_bytes();
  if (a.payload_length >= 0) {
    length = static_cast<std::size_t>(a.payload_length);
  } else {
    // RawSample = encapsulation (4) + seq (4) + sequence length (4) + payload: size the payload so the whole
    // sample is as large as the request; checked against the serializer below.
    const std::size_t overhead = poinsot::bench::raw_sample_wire_bytes(0);
    if (request_bytes == 0 || overhead == 0 || request_bytes < overhead) {
      std::cerr << "bench_raw_pingpong: cannot size the payload (request " << request_bytes << " B, overhead "
                << overhead << " B)\n";
      return 1;
    }
    length = request_bytes - overhead;
  }
  const std::size_t sample_bytes = poinsot::bench::raw_sample_wire_bytes(length);
  if (sample_bytes == 0) {
    std::cerr << "bench_raw_pingpong: cannot serialize a sample of " << length << " payload octets\n";
    return 1;
  }

  std::mutex m;
  std::condition_variable cv;
  std::uint32_t expected = 0;
  std::optional<Clock::time_point> arrived;
  BusOptions o{a.domain_id, a.config_dir, kPingTopic, kPongTopic, {}};
  o.on_sample = [&](std::uint32_t seq, std::size_t) {
    const auto now = Clock::now();  // before the lock: the time the echo reached this process
    std::lock_guard lock(m);
    if (seq != expected || arrived) return;  // a late echo of a timed-out round trip
    arrived = now;
    cv.notify_one();
  };
  std::unique_ptr<RawBus> bus = make_bus(a.vendor, o);
  if (!bus) return 1;
  if (!wait_matched(*bus, a.wait_match_s)) {
    std::cerr << "bench_raw_pingpong ping: pong not matched within " << a.wait_match_s << " s\n";
    return 1;
  }
  const std::vector<std::uint8_t> payload(length, 0xA5);
  std::uint32_t seq = 0;
  // One round trip; the time from write to echo, or nothing after `timeout`.
  const auto round_trip = [&](Clock::duration timeout) -> std::optional<double> {
    ++seq;
    {
      std::lock_guard lock(m);
      expected = seq;
      arrived.reset();
    }
    const auto sent = Clock::now();
    if (!bus->write(seq, payload)) return std::nullopt;
    std::unique_lock lock(m);
    if (!cv.wait_until(lock, sent + timeout, [&] { return arrived.has_value(); })) return std::nullopt;
    return std::chrono::duration<double, std::micro>(*arrived - sent).count();
  };

  // Warm-up: the first samples can race discovery (a writer may see the match before the remote reader has
  // matched back, and volatile samples are then dropped), so short waits and re-tries until `warmup` echoes came.
  const auto warmup_deadline = Clock::now() + std::chrono::seconds(30);
  int warm = 0;
  while (warm < a.warmup) {
    if (Clock::now() >= warmup_deadline || signalled()) {
      std::cerr << "bench_raw_pingpong ping: only " << warm << " of " << a.warmup << " warm-up echoes in 30 s\n";
      return 1;
    }
    if (round_trip(std::chrono::milliseconds(100))) ++warm;
  }

  const auto rtt_timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.rtt_timeout_s));
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(a.round_trips));
  int timeouts = 0;
  bool interrupted = false;
  const auto start = Clock::now();
  const auto pause = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(a.pause_ms));
  for (int i = 0; i < a.round_trips; ++i) {
    if (signalled()) {
      interrupted = true;
      break;
    }
    // With a pause both sides go idle between round trips, as a planner between requests does: the round trip
    // then pays the wake-ups (threads, and on a VM the idle vCPU) that a back-to-back loop never sees.
    if (i > 0 && pause > Clock::duration::zero()) std::this_thread::sleep_for(pause);
    if (auto t = round_trip(rtt_timeout)) {
      rtt_us.push_back(*t);
    } else if (++timeouts > a.max_timeouts) {
      std::cerr << "bench_raw_pingpong ping: more than " << a.max_timeouts << " round trips without an echo\n";
      break;
    }
  }
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  // Tell the pong to leave; a few times, and time for reliable delivery before our participant goes.
  for (int k = 0; k < 3; ++k) {
    if (!bus->write(kStopSeq, payload)) break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  bus.reset();

  std::vector<double> sorted = rtt_us;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double v : sorted) sum += v;
  const nlohmann::json out = {{"role", "ping"},
                              {"vendor", a.vendor},
                              {"domain", a.domain_id},
                              {"round_trips", sorted.size()},
                              {"requested_round_trips", a.round_trips},
                              {"warmup", a.warmup},
                              {"pause_ms", a.pause_ms},
                              {"timeouts", timeouts},
                              {"request_bytes", request_bytes},
                              {"sample_bytes", sample_bytes},
                              {"payload_length", length},
                              {"rtt_us_min", sorted.empty() ? 0.0 : sorted.front()},
                              {"rtt_us_median", percentile(sorted, 0.5)},
                              {"rtt_us_p90", percentile(sorted, 0.9)},
                              {"rtt_us_p99", percentile(sorted, 0.99)},
                              {"rtt_us_max", sorted.empty() ? 0.0 : sorted.back()},
                              {"rtt_us_mean", sorted.empty() ? 0.0 : sum / static_cast<double>(sorted.size())},
                              {"elapsed_s", elapsed_s},
                              {"interrupted", interrupted}};
  std::cout << out.dump() << std::endl;
  if (interrupted) return 130;
  return timeouts > a.max_timeouts || sorted.empty() ? 1 : 0;
}

}  // namespace

static int run_main(int argc, char** argv) {
  // Signals are taken synchronously (polled) so that the participant is always deleted: a killed Fast DDS process
  // leaves files in /dev/shm. Blocked before any middleware thread exists, so every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  Args a;
  a.config_dir = default_config_dir();
  CLI::App app{"Raw DDS ping-pong (bench/README.md): two processes, reliable, volatile, keep-last, loopback only"};
  app.add_option("--vendor", a.vendor, "fastdds | cyclonedds")
      ->required()
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  app.add_option("--role", a.role, "ping | pong")->required()->check(CLI::IsMember({"ping", "pong"}));
  app.add_option("--domain", a.domain_id, "DDS domain id")->required()->check(CLI::Range(0, 232));
  app.add_option("--config-dir", a.config_dir, "directory of fastdds_profiles.xml and cyclonedds.xml")
      ->capture_default_str();
  app.add_option("--round-trips", a.round_trips, "measured round trips (ping)")
      ->check(CLI::Range(1, 10'000'000))
      ->capture_default_str();
  app.add_option("--warmup", a.warmup, "round trips before measuring (ping)")
      ->check(CLI::Range(0, 1'000'000))
      ->capture_default_str();
  app.add_option("--payload-length", a.payload_length,
                 "payload octets (-1: the whole sample as large as a serialized ManeuverRequest)")
      ->check(CLI::Range(-1, 4096))
      ->capture_default_str();
  app.add_option("--wait-match", a.wait_match_s, "wait this long for the other side [s]")->capture_default_str();
  app.add_option("--rtt-timeout", a.rtt_timeout_s, "a round trip without an echo after this long is lost [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-timeouts", a.max_timeouts, "stop after more lost round trips than this")->capture_default_str();
  app.add_option("--pause-ms", a.pause_ms, "ping: idle this long between measured round trips [ms]")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--max-seconds", a.max_seconds, "pong: leave after this long regardless [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // The project's configuration only (see the top of this file).
  for (const char* var : {"FASTRTPS_DEFAULT_PROFILES_FILE", "CYCLONEDDS_URI"}) {
    if (std::getenv(var) != nullptr) {  // NOLINT(concurrency-mt-unsafe): no thread yet
      std::cerr << "bench_raw_pingpong: ignoring " << var << " (the project's loopback-only config is used)\n";
      unsetenv(var);  // NOLINT(concurrency-mt-unsafe)
    }
  }
  return a.role == "ping" ? run_ping(a) : run_pong(a);
}

int main(int argc, char** argv) {
  try {
    return run_main(argc, argv);
  } catch (const std::exception& e) {
    // Nothing may end the process without a word (bad_alloc, a CLI11 or vendor exception): say what, exit 2.
    std::cerr << "bench_raw_pingpong: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "bench_raw_pingpong: unknown error\n";
  }
  return 2;
}
