#include "poinsot/component/shutdown.hpp"

#include <csignal>
#include <ctime>

namespace poinsot::component {
namespace {
sigset_t shutdown_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

Shutdown::Shutdown() {
  const sigset_t set = shutdown_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this] { run(); });
}

Shutdown::~Shutdown() {
  stop_thread_ = true;
  if (thread_.joinable()) thread_.join();
}

void Shutdown::run() {
  const sigset_t set = shutdown_signals();
  // A bounded wait so that the destructor can stop this thread without sending itself a signal.
  const timespec period{0, 100'000'000};
  while (!stop_thread_.load()) {
    const int sig = sigtimedwait(&set, nullptr, &period);
    if (sig > 0) {
      signal_ = sig;
      request();
    }
  }
}

void Shutdown::request() noexcept {
  {
    std::lock_guard lock(m_);
    requested_.store(true, std::memory_order_release);
  }
  cv_.notify_all();
}

bool Shutdown::wait_for(std::chrono::steady_clock::duration d) {
  std::unique_lock lock(m_);
  return cv_.wait_for(lock, d, [this] { return requested(); });
}

}  // namespace poinsot::component
