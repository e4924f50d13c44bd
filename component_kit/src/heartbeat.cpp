#include "poinsot/component/heartbeat.hpp"

#include <string>
#include <utility>

#include <spdlog/spdlog.h>

namespace poinsot::component {

transport::Heartbeat base_heartbeat(const char* component_name, const CommonOptions& common,
                                    std::string lifecycle_state, std::chrono::steady_clock::time_point started,
                                    const transport::Participant* participant) {
  transport::Heartbeat hb;
  hb.component_name = component_name;
  hb.instance_name = common.instance;
  hb.lifecycle_state = std::move(lifecycle_state);
  hb.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (participant != nullptr) {
    hb.incompatible_qos = participant->events().incompatible_qos();
    hb.deadline_missed = participant->events().deadline_missed();
    hb.liveliness_changed = participant->events().count(transport::EventKind::liveliness_changed);
    hb.foreign_schema = participant->events().count(transport::EventKind::foreign_schema);
  }
  hb.transport = common.transport;
  hb.security_enabled = security_enabled(common);
  return hb;
}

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
