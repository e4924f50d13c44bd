// A bare participant that subscribes to every Poinsot topic for a while and prints what reached it, as one JSON
// line: {"maneuver_request":n, ..., "secure_heartbeats":n}. With --security-dir it joins with those credentials,
// without it as plain DDS: the eavesdropper of the refusal tests. Exit 2 when the participant or a reader cannot be
// created.
#include <CLI/CLI.hpp>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "poinsot/transport/transport.hpp"

namespace tp = poinsot::transport;

namespace {
// SIGTERM (a failing test's Process destructor) ends the listening early but still deletes the participant, so
// Fast DDS leaves nothing in /dev/shm.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) {
  g_stop = 1;
}
}  // namespace

int run(int argc, char** argv) {
  CLI::App app("security probe");
  std::string transport = "fastdds", dir, identity = "monitor", log;
  int domain = 0;
  double seconds = 5.0;
  app.add_option("--transport", transport);
  app.add_option("--domain", domain);
  app.add_option("--security-dir", dir);
  app.add_option("--security-identity", identity);
  app.add_option("--security-log", log);
  app.add_option("--seconds", seconds);
  CLI11_PARSE(app, argc, argv);

  auto backend = tp::backend_from_string(transport);
  if (!backend) return 2;
  tp::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "poinsot-security-probe";
  if (!dir.empty()) {
    po.security = tp::security_from_dir(dir, identity);
    po.security.log_file = log;
  }
  auto p = tp::make_participant(*backend, po);
  if (!p) {
    std::fprintf(stderr, "probe: %s\n", std::string(p.error().message()).c_str());
    return 2;
  }
  std::array<std::atomic<int>, tp::kTopicCount> counts{};
  const auto count = [&counts](tp::TopicId t) { counts[static_cast<std::size_t>(t)].fetch_add(1); };
  auto r1 = (*p)->create_reader<tp::ManeuverRequest>(
      [&](const tp::ManeuverRequest&) { count(tp::TopicId::maneuver_request); });
  auto r2 =
      (*p)->create_reader<tp::ManeuverStatus>([&](const tp::ManeuverStatus&) { count(tp::TopicId::maneuver_status); });
  auto r3 = (*p)->create_reader<tp::ReferenceProfile>(
      [&](const tp::ReferenceProfile&) { count(tp::TopicId::reference_profile); });
  auto r4 = (*p)->create_reader<tp::AttitudeTelemetry>(
      [&](const tp::AttitudeTelemetry&) { count(tp::TopicId::attitude_telemetry); });
  std::atomic<int> secure_heartbeats{0};
  auto r5 = (*p)->create_reader<tp::Heartbeat>([&](const tp::Heartbeat& h) {
    count(tp::TopicId::heartbeat);
    if (h.security_enabled) secure_heartbeats.fetch_add(1);
  });
  if (!r1 || !r2 || !r3 || !r4 || !r5) {
    std::fprintf(stderr, "probe: reader creation failed\n");
    return 2;
  }
  std::fprintf(stderr, "probe: listening\n");
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (g_stop == 0 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::string out = "{";
  for (const auto& t : tp::all_topics()) {
    if (out.size() > 1) out += ",";
    out +=
        "\"" + std::string(tp::to_string(t.id)) + "\":" + std::to_string(counts[static_cast<std::size_t>(t.id)].load());
  }
  std::printf("%s,\"secure_heartbeats\":%d}\n", out.c_str(), secure_heartbeats.load());
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. a malformed number on the command line: a reason, not an abort
    std::cerr << "security_probe: " << e.what() << '\n';
    return 64;
  }
}
