#include "poinsot/component/events.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <utility>

namespace poinsot::component {

namespace tp = poinsot::transport;

const EventInfo& event_info(EventId id) noexcept {
  for (const EventInfo& e : kEventTable) {
    if (e.id == id) return e;
  }
  return kEventTable[0];  // unreachable while every enumerator has its row (tests/tester checks)
}

const EventInfo* find_event(std::uint32_t id) noexcept {
  for (const EventInfo& e : kEventTable) {
    if (static_cast<std::uint32_t>(e.id) == id) return &e;
  }
  return nullptr;
}

double unix_time_s() noexcept {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

tp::EventReport make_event(std::string_view component, std::string_view instance, EventId id, std::string_view text,
                           std::uint64_t sequence, double time_s) {
  const EventInfo& info = event_info(id);
  tp::EventReport e;
  e.component_name = std::string(component.substr(0, tp::kMaxIdLength));
  e.instance_name = std::string(instance.substr(0, tp::kMaxIdLength));
  e.severity = info.severity;
  e.event_id = static_cast<std::uint32_t>(id);
  e.event_name = std::string(info.name);
  e.text = std::string(text.substr(0, tp::kMaxEventTextLength));
  e.time_s = time_s;
  e.event_sequence = sequence;
  return e;
}

EventLog::EventLog(std::string component, std::string instance)
    : component_(std::move(component)), instance_(std::move(instance)) {}

EventLog::~EventLog() {
  stop();
}

void EventLog::raise(EventId id, std::string_view text) noexcept {
  try {
    const EventInfo& info = event_info(id);
    const auto level = info.severity == tp::EventSeverity::error     ? spdlog::level::err
                       : info.severity == tp::EventSeverity::warning ? spdlog::level::warn
                                                                     : spdlog::level::info;
    spdlog::log(level, "event {} {}: {}", static_cast<std::uint32_t>(id), info.name, text);
    std::lock_guard lock(m_);
    if (queue_.size() >= kEventQueueCapacity) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    queue_.push_back(make_event(component_, instance_, id, text, sequence_.fetch_add(1) + 1, unix_time_s()));
    cv_.notify_one();
  } catch (...) {  // allocation failure: the event is lost, the caller (maybe a middleware thread) carries on
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

void EventLog::start(tp::Writer<tp::EventReport> writer) {
  if (thread_.joinable()) return;
  {
    std::lock_guard lock(m_);
    writer_.emplace(std::move(writer));
    stop_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void EventLog::stop() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(m_);
  writer_.reset();
}

// Writes outside the lock: raise() must never wait for the middleware.
void EventLog::run() {
  std::unique_lock lock(m_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    while (!queue_.empty()) {
      tp::EventReport e = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      if (auto s = writer_->write(e); !s) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        spdlog::warn("event {} not written: {}", e.event_sequence, s.error().message());
      }
      lock.lock();
    }
    if (stop_) return;
  }
}

}  // namespace poinsot::component
