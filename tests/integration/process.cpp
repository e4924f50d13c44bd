#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#ifndef POINSOT_BIN_DIR
#error "POINSOT_BIN_DIR must be defined"
#endif
#ifndef POINSOT_TEST_OUT_DIR
#error "POINSOT_TEST_OUT_DIR must be defined"
#endif

namespace poinsot::itest {

namespace fs = std::filesystem;

std::string bin(const std::string& exe) {
  return std::string(POINSOT_BIN_DIR) + "/" + exe;
}

std::string test_dir(const std::string& test_name) {
  const fs::path d = fs::path(POINSOT_TEST_OUT_DIR) / test_name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

Process::Process(const std::string& name, const std::string& exe, const std::vector<std::string>& args,
                 const std::string& dir, const std::map<std::string, std::string>& env)
    : name_(name), out_path_(dir + "/" + name + ".out"), err_path_(dir + "/" + name + ".err") {
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_s.size() + 1);
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::map<std::string, std::string> merged;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos) merged[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const auto& [k, v] : env) merged[k] = v;
  std::vector<std::string> env_s;
  env_s.reserve(merged.size());
  for (const auto& [k, v] : merged) {
    std::string kv = k;
    kv += '=';
    kv += v;
    env_s.push_back(std::move(kv));
  }
  std::vector<char*> envp;
  envp.reserve(env_s.size() + 1);
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("posix_spawn " + exe + ": " + std::strerror(rc));
}

Process::~Process() {
  if (!status_) terminate(std::chrono::milliseconds(5000));
}

bool Process::running() {
  if (status_) return false;
  return !wait(std::chrono::milliseconds(0)).has_value();
}

std::optional<ExitStatus> Process::wait(std::chrono::milliseconds timeout) {
  if (status_) return status_;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int st = 0;
    const pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      ExitStatus es;
      es.exited = WIFEXITED(st);
      es.code = es.exited ? WEXITSTATUS(st) : WTERMSIG(st);
      status_ = es;
      return status_;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

ExitStatus Process::terminate(std::chrono::milliseconds grace) {
  if (status_) return *status_;
  ::kill(pid_, SIGTERM);
  if (auto s = wait(grace)) return *s;
  return kill9();
}

ExitStatus Process::kill9() {
  if (status_) return *status_;
  ::kill(pid_, SIGKILL);
  return *wait(std::chrono::milliseconds(10000));
}

std::string Process::stdout_text() const {
  return read_file(out_path_);
}
std::string Process::stderr_text() const {
  return read_file(err_path_);
}

std::set<std::string> orphaned_shm_files() {
  std::set<std::string> in_use;
  std::error_code ec;
  for (const auto& p : fs::directory_iterator("/proc", ec)) {
    const std::string pid = p.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(p.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) in_use.insert(line.substr(at + 9));
    }
    for (const auto& fd : fs::directory_iterator(p.path() / "fd", ec)) {
      const auto target = fs::read_symlink(fd.path(), ec).string();
      if (target.starts_with("/dev/shm/")) in_use.insert(target.substr(9));
    }
  }
  std::set<std::string> orphans;
  for (const auto& f : fs::directory_iterator("/dev/shm", ec)) {
    const std::string n = f.path().filename().string();
    if (!n.starts_with("fastrtps_") && !n.starts_with("sem.fastrtps_")) continue;
    std::string owner = n;
    // A port's semaphore is opened only while the port is written to; the port segment itself stays mapped.
    if (owner.starts_with("sem.") && owner.ends_with("_mutex")) owner = owner.substr(4, owner.size() - 10);
    if (!in_use.contains(owner) && !in_use.contains(n)) orphans.insert(n);
  }
  return orphans;
}

}  // namespace poinsot::itest
