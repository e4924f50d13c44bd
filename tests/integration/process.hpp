// Spawning, signalling and reaping the real component executables for the multi-process tests.
// Contract: test code only; not thread-safe; every Process is terminated (SIGTERM, then SIGKILL) by its destructor
// so a failing test never leaves a DDS process behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace poinsot::itest {

struct ExitStatus {
  bool exited = false;  ///< normal exit (else killed by a signal)
  int code = -1;        ///< exit code, or the signal number when !exited
};

class Process {
 public:
  /// Starts `exe` (a file in the build's bin/) with `args`; stdout and stderr go to <dir>/<name>.out / .err.
  /// `env` entries override the inherited environment (e.g. POINSOT_TRANSPORT).
  Process(const std::string& name, const std::string& exe, const std::vector<std::string>& args, const std::string& dir,
          const std::map<std::string, std::string>& env = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] bool running();
  /// Waits up to `timeout` for the process to end on its own.
  std::optional<ExitStatus> wait(std::chrono::milliseconds timeout);
  /// SIGTERM and wait (SIGKILL after `grace`).
  ExitStatus terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(10000));
  /// SIGKILL and reap.
  ExitStatus kill9();

  [[nodiscard]] std::string stdout_text() const;
  [[nodiscard]] std::string stderr_text() const;
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_, out_path_, err_path_;
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

[[nodiscard]] std::string bin(const std::string& exe);
/// A fresh directory for one test's logs and outputs.
[[nodiscard]] std::string test_dir(const std::string& test_name);
[[nodiscard]] std::string read_file(const std::string& path);
[[nodiscard]] std::vector<std::string> lines(const std::string& text);

/// Fast DDS shared-memory files in /dev/shm that no process has mapped or open: the leftovers of a process that
/// died without deleting its participant. Robust with other DDS tests running in parallel (their files are in use).
[[nodiscard]] std::set<std::string> orphaned_shm_files();

}  // namespace poinsot::itest
