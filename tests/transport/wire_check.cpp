// Multi-process transport test driver: starts two real poinsot-transport-probe processes on localhost (any backend
// on either side), then checks what crossed the wire against the expected messages, field by field, and that the
// processes left nothing behind in /dev/shm.
//
//   wire_check --probe PATH --scenario cross|late_joiner|retired|burst|reader_gone|incompatible_qos
//              --writer B --reader B --topic T --domain D [--count N]
//
// cross:            reader first; writer waits for the match, writes N; the reader must get all N, each equal.
// late_joiner:      writer writes N (transient-local) before any reader exists; a reader started afterwards must
//                   get all N.
// retired:          as late_joiner, but the writer unregisters the first of its N samples' instances before the
//                   reader exists: the reader must get exactly the other N-1 (a retired instance is gone).
// burst:            as cross, but the writer writes N back to back (e.g. 1,000 requests): zero loss.
// reader_gone:      as cross, and the lingering writer must see the reader's deletion (its match ends) within 3 s
//                   of the reader's exit, well inside the 10 s lease that would otherwise end it.
// incompatible_qos: best-effort writer, reader requesting reliable; both sides must report the incompatibility
//                   through the events callback (and count it), naming the reliability policy.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "poinsot/transport/topics.hpp"
#include "support/samples.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

int g_failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    ++g_failures;
    std::cerr << "FAIL: " << what << '\n';
  }
}

struct Child {
  pid_t pid = -1;
  fs::path out;
  int status = -1;
  bool done = false;
};

Child spawn(const std::vector<std::string>& args, const fs::path& out) {
  Child c;
  c.out = out;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cerr << "spawn:";
  for (const auto& a : args) std::cerr << ' ' << a;
  std::cerr << '\n';
  if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return c;
}

std::vector<json> lines(const Child& c) {
  std::vector<json> v;
  std::ifstream in(c.out);
  std::string line;
  while (std::getline(in, line)) {
    auto j = json::parse(line, nullptr, false);
    if (!j.is_discarded()) v.push_back(std::move(j));
  }
  return v;
}

bool has_line(const Child& c, const std::string& kind) {
  for (const auto& j : lines(c)) {
    if (j.value("kind", "") == kind) return true;
  }
  return false;
}

bool wait_line(const Child& c, const std::string& kind, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (has_line(c, kind)) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// Waits for exit; after the timeout, SIGTERM (the probe shuts down cleanly), then SIGKILL.
void reap(Child& c, std::chrono::milliseconds timeout, bool escalate = true) {
  if (c.pid <= 0 || c.done) return;
  const auto end = std::chrono::steady_clock::now() + timeout;
  bool termed = false;
  for (;;) {
    if (waitpid(c.pid, &c.status, WNOHANG) == c.pid) {
      c.done = true;
      return;
    }
    if (std::chrono::steady_clock::now() > end) {
      if (!escalate) return;
      if (!termed) {
        kill(c.pid, SIGTERM);
        termed = true;
      } else if (std::chrono::steady_clock::now() > end + 5s) {
        kill(c.pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(10ms);
  }
}

int exit_code(const Child& c) {
  return WIFEXITED(c.status) ? WEXITSTATUS(c.status) : 128 + WTERMSIG(c.status);
}

std::set<std::string> shm_files() {
  std::set<std::string> s;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev/shm", ec)) s.insert(e.path().filename().string());
  return s;
}

// A /dev/shm file some live process still maps or holds open (another test running in parallel).
bool in_use(const std::string& name) {
  const std::string path = "/dev/shm/" + name;
  std::error_code ec;
  for (const auto& p : fs::directory_iterator("/proc", ec)) {
    std::ifstream maps(p.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      if (line.find(path) != std::string::npos) return true;
    }
    std::error_code ec2;
    for (const auto& fd : fs::directory_iterator(p.path() / "fd", ec2)) {
      std::error_code ec3;
      if (fs::read_symlink(fd.path(), ec3).string() == path) return true;
    }
  }
  return false;
}

// Fast DDS names its port segments and their mutexes after the port (7400 + 250·domain + offset, one 250-port block
// per domain), so those can be told apart from a parallel test's; other segments are attributed by being in use.
std::optional<int> domain_of_port_file(const std::string& name) {
  const auto pos = name.find("fastrtps_port");
  if (pos == std::string::npos) return std::nullopt;
  int port = 0;
  const char* digits = name.c_str() + pos + 13;
  if (std::from_chars(digits, name.c_str() + name.size(), port).ec != std::errc{} || port < 7400) return std::nullopt;
  return (port - 7400) / 250;
}

// Files left by a dead process: not in use now, nor a second later (Fast opens some semaphores only briefly).
std::vector<std::string> leftovers(const std::set<std::string>& before, std::optional<int> own_domain) {
  std::vector<std::string> suspects;
  for (const auto& f : shm_files()) {
    if (before.count(f) != 0 || in_use(f)) continue;
    if (own_domain) {
      const auto d = domain_of_port_file(f);
      if (d && *d != *own_domain) continue;
    }
    suspects.push_back(f);
  }
  if (suspects.empty()) return suspects;
  std::this_thread::sleep_for(1s);
  const auto now = shm_files();
  std::vector<std::string> left;
  for (const auto& f : suspects) {
    if (now.count(f) != 0 && !in_use(f)) left.push_back(f);
  }
  return left;
}

std::vector<json> samples_of(const Child& c) {
  std::vector<json> v;
  for (const auto& j : lines(c)) {
    if (j.value("kind", "") == "sample") v.push_back(j["data"]);
  }
  return v;
}

// DDS orders samples per instance only (every test message is its own instance or alternates between two), so the
// comparison is of the multisets: each expected message received exactly once, equal in every field.
// The reader must have received exactly the samples first..count-1, in any order.
void check_samples(const Child& reader, poinsot::transport::TopicId topic, int count, int first = 0) {
  const auto got = samples_of(reader);
  check(static_cast<int>(got.size()) == count - first,
        "received " + std::to_string(got.size()) + " samples, expected " + std::to_string(count - first));
  std::multiset<std::string> received;
  for (const auto& j : got) received.insert(j.dump());
  for (int i = first; i < count; ++i) {
    const json expected = poinsot::transport::testing::sample_json(topic, i);
    auto it = received.find(expected.dump());
    if (it != received.end()) {
      received.erase(it);
      continue;
    }
    std::string diff = "no received sample equals expected sample " + std::to_string(i);
    if (static_cast<std::size_t>(i) < got.size()) {
      diff += "; vs received #" + std::to_string(i) + ": " +
              json::diff(expected, got[static_cast<std::size_t>(i)]).dump().substr(0, 1500);
    }
    check(false, diff);
  }
}

json summary_of(const Child& c) {
  for (const auto& j : lines(c)) {
    if (j.value("kind", "") == "summary") return j;
  }
  return {};
}

bool saw_event(const Child& c, const std::string& kind, const std::string& detail) {
  for (const auto& j : lines(c)) {
    if (j.value("kind", "") == "event" && j.value("event", "") == kind && j.value("detail", "") == detail) return true;
  }
  return false;
}

int run(int argc, char** argv) {
  std::string probe, scenario, writer, reader, topic_name, domain, snapshot;
  int count = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--probe") {
      probe = v;
    } else if (k == "--scenario") {
      scenario = v;
    } else if (k == "--writer") {
      writer = v;
    } else if (k == "--reader") {
      reader = v;
    } else if (k == "--topic") {
      topic_name = v;
    } else if (k == "--domain") {
      domain = v;
    } else if (k == "--count") {
      count = std::stoi(v);
    } else if (k == "--snapshot") {
      snapshot = v;
    }
  }
  if (scenario == "shm_snapshot") {
    // Run before all DDS tests (a ctest fixture setup): files already there belong to nobody in this run.
    std::ofstream out(snapshot);
    for (const auto& f : shm_files()) out << f << '\n';
    return out ? 0 : 1;
  }
  if (scenario == "shm_clean") {
    // Run after all DDS tests (a ctest fixture cleanup): nothing of Fast DDS that this run created may remain that
    // no process uses. Files listed by the setup snapshot were there before the run (another run's crash, say).
    std::set<std::string> before;
    if (!snapshot.empty()) {
      std::ifstream in(snapshot);
      for (std::string line; std::getline(in, line);) before.insert(line);
    }
    for (const auto& f : leftovers(before, std::nullopt)) {
      if (f.find("fastrtps") != std::string::npos || f.find("fastdds") != std::string::npos) {
        check(false, "left in /dev/shm: " + f);
      }
    }
    std::cerr << "shm_clean: " << (g_failures == 0 ? "PASS" : "FAIL") << '\n';
    return g_failures == 0 ? 0 : 1;
  }
  const auto topic = poinsot::transport::topic_from_string(topic_name);
  if (probe.empty() || !topic || domain.empty()) {
    std::cerr << "usage: wire_check --probe P --scenario S --writer B --reader B --topic T --domain D [--count N]\n";
    return 64;
  }

  const auto shm_before = shm_files();
  const fs::path dir = fs::temp_directory_path() / ("poinsot-wire-" + domain + "-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::vector<std::string> common{"--domain", domain, "--topic", topic_name, "--timeout-ms", "20000"};
  auto args = [&](const std::string& backend, std::vector<std::string> extra) {
    std::vector<std::string> a{probe, "--backend", backend};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto t0 = std::chrono::steady_clock::now();
  Child w, r;
  if (scenario == "cross" || scenario == "burst" || scenario == "reader_gone") {
    r = spawn(args(reader, {"--mode", "receive", "--count", std::to_string(count)}), dir / "reader.jsonl");
    check(wait_line(r, "ready", 10s), "reader ready");
    w = spawn(args(writer, {"--mode", "publish", "--count", std::to_string(count), "--wait-matched", "1",
                            "--linger-until-unmatched", "--interval-ms", scenario == "burst" ? "0" : "10"}),
              dir / "writer.jsonl");
  } else if (scenario == "late_joiner") {
    w = spawn(args(writer, {"--mode", "publish", "--count", std::to_string(count), "--wait-matched", "0",
                            "--linger-until-unmatched"}),
              dir / "writer.jsonl");
    check(wait_line(w, "written", 10s), "writer wrote before any reader existed");
    std::this_thread::sleep_for(200ms);
    r = spawn(args(reader, {"--mode", "receive", "--count", std::to_string(count)}), dir / "reader.jsonl");
  } else if (scenario == "retired") {
    w = spawn(args(writer, {"--mode", "publish", "--count", std::to_string(count), "--wait-matched", "0",
                            "--unregister-first", "1", "--linger-until-unmatched"}),
              dir / "writer.jsonl");
    check(wait_line(w, "written", 10s), "writer wrote and unregistered before any reader existed");
    std::this_thread::sleep_for(200ms);
    r = spawn(args(reader, {"--mode", "receive", "--count", std::to_string(count - 1), "--settle-ms", "1000"}),
              dir / "reader.jsonl");
  } else if (scenario == "incompatible_qos") {
    // The writer stays until the reader is done: a writer that left at once could be forgotten by the reader's
    // middleware before it compared the QoS.
    w = spawn(args(writer, {"--mode", "publish", "--count", "0", "--linger-until-unmatched", "--until-event",
                            "offered_incompatible_qos"}),
              dir / "writer.jsonl");
    r = spawn(args(reader, {"--mode", "receive", "--count", "0", "--reliability", "reliable", "--until-event",
                            "requested_incompatible_qos", "--linger-until-unmatched"}),
              dir / "reader.jsonl");
    // Both stay until both have reported (or 15 s): one that left early could be forgotten by the other's middleware
    // before it compared the QoS.
    const auto end = std::chrono::steady_clock::now() + 15s;
    auto reported = [](const Child& c, const std::string& kind) {
      for (const auto& j : lines(c)) {
        if (j.value("event", "") == kind) return true;
      }
      return false;
    };
    while (std::chrono::steady_clock::now() < end &&
           !(reported(r, "requested_incompatible_qos") && reported(w, "offered_incompatible_qos"))) {
      std::this_thread::sleep_for(20ms);
    }
    kill(r.pid, SIGTERM);
  } else {
    std::cerr << "unknown scenario " << scenario << '\n';
    return 64;
  }
  check(w.pid > 0 && r.pid > 0, "spawned both probes");
  reap(r, 25s);
  // The reader's going is what ends a lingering writer. A departed reader that was never announced as deleted
  // would be noticed only when its participant's lease (10 s) expires; after a grace second, SIGTERM it (the probe
  // then shuts down cleanly). reader_gone asserts that the announcement arrived and was understood.
  if (scenario == "reader_gone") {
    reap(w, 3s, false);
    check(w.done, "writer saw its reader leave within 3 s of the reader's exit");
  }
  reap(w, 1s);
  reap(w, 25s);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  check(exit_code(r) == 0, "reader exit code " + std::to_string(exit_code(r)));
  check(exit_code(w) == 0, "writer exit code " + std::to_string(exit_code(w)));

  if (scenario == "incompatible_qos") {
    check(saw_event(r, "requested_incompatible_qos", "reliability"), "reader reported requested_incompatible_qos");
    check(summary_of(r)["events"].value("requested_incompatible_qos", 0) >= 1, "reader counted the event");
    check(saw_event(w, "offered_incompatible_qos", "reliability"), "writer reported offered_incompatible_qos");
    check(summary_of(w)["events"].value("offered_incompatible_qos", 0) >= 1, "writer counted the event");
    check(samples_of(r).empty(), "no sample crossed an incompatible match");
  } else if (scenario == "retired") {
    check_samples(r, *topic, count, 1);
  } else {
    check_samples(r, *topic, count);
  }

  // Files our probes created must be gone; files of another domain or in use belong to a parallel test.
  for (const auto& f : leftovers(shm_before, std::stoi(domain))) check(false, "left in /dev/shm: " + f);
  std::cerr << "scenario " << scenario << " " << writer << " -> " << reader << " " << topic_name << ": "
            << (g_failures == 0 ? "PASS" : "FAIL") << " in " << elapsed_s << " s (outputs in " << dir << ")\n";
  if (g_failures == 0) fs::remove_all(dir);
  return g_failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. a bad --count: a test failure with a reason, not an abort
    std::cerr << "wire_check: " << e.what() << '\n';
    return 2;
  }
}
