#include "poinsot/component/heartbeat.hpp"

#include <spdlog/spdlog.h>

namespace poinsot::component {

HeartbeatPublisher::HeartbeatPublisher(transport::Writer<transport::Heartbeat> writer, Fill fill,
                                       std::chrono::milliseconds period)
    : writer_(std::move(writer)), fill_(std::move(fill)), period_(period) {}

HeartbeatPublisher::~HeartbeatPublisher() {
  stop();
}

void HeartbeatPublisher::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void HeartbeatPublisher::stop() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void HeartbeatPublisher::publish_now() {
  std::lock_guard lock(m_);
  const transport::Heartbeat hb = fill_();
  if (auto s = writer_.write(hb); !s) spdlog::warn("heartbeat not written: {}", s.error().message());
}

void HeartbeatPublisher::run() {
  auto next = std::chrono::steady_clock::now();
  for (;;) {
    publish_now();
    next += period_;
    std::unique_lock lock(m_);
    if (cv_.wait_until(lock, next, [this] { return stop_; })) return;
  }
}

}  // namespace poinsot::component
