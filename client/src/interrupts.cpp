#include "poinsot/client/interrupts.hpp"

#include <pthread.h>

#include <ctime>

namespace poinsot::client {

Interrupts::Interrupts() {
  sigemptyset(&signals_);
  sigaddset(&signals_, SIGINT);
  sigaddset(&signals_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
}

bool Interrupts::wait(std::chrono::steady_clock::duration d) {
  if (interrupted_) return true;
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  const timespec ts{static_cast<time_t>(ns > 0 ? ns / 1'000'000'000 : 0),
                    static_cast<long>(ns > 0 ? ns % 1'000'000'000 : 0)};
  if (sigtimedwait(&signals_, nullptr, &ts) > 0) interrupted_ = true;
  return interrupted_;
}

}  // namespace poinsot::client
