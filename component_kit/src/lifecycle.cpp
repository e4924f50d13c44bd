#include "poinsot/component/lifecycle.hpp"

#include <spdlog/spdlog.h>

namespace poinsot::component {

namespace tp = poinsot::transport;

std::string_view to_string(LifecycleState s) noexcept {
  switch (s) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::inactive:
      return "inactive";
    case LifecycleState::active:
      return "active";
    case LifecycleState::finalized:
      return "finalized";
    case LifecycleState::degraded:
      return "degraded";
  }
  return "unknown";
}

ComponentBase::ComponentBase(const char* role, CommonOptions common)
    : role_(role), common_(std::move(common)), events_(role_, common_.instance) {}

void ComponentBase::on_event(const tp::Event& /*e*/) {}

void ComponentBase::dispatch_event(const tp::Event& e) {
  const auto topic = static_cast<std::size_t>(e.topic);
  const auto first = [&](auto& flags) { return topic < flags.size() && !flags[topic].exchange(true); };
  const std::string where = std::string(tp::to_string(e.topic)) + (e.detail.empty() ? "" : ": " + e.detail);
  switch (e.kind) {
    case tp::EventKind::foreign_schema:
      // Once per topic: a peer of another build sends every sample so; the heartbeat counts them all.
      if (first(foreign_raised_)) raise(EventId::foreign_schema, where + " (further ones counted in the heartbeat)");
      break;
    case tp::EventKind::invalid_sample:
      if (first(invalid_raised_)) raise(EventId::invalid_sample, where);
      break;
    case tp::EventKind::callback_failed:
      if (first(callback_raised_)) raise(EventId::callback_failed, where);
      break;
    case tp::EventKind::offered_incompatible_qos:
    case tp::EventKind::requested_incompatible_qos:
      raise(EventId::incompatible_qos, std::string(tp::to_string(e.kind)) + " on " + where);
      break;
    case tp::EventKind::liveliness_lost:
      raise(EventId::liveliness_lost, where);
      break;
    case tp::EventKind::sample_lost:
    case tp::EventKind::sample_rejected:
      // Once per topic: best-effort telemetry loses samples by design; the participant counts every one.
      if (first(lost_raised_)) raise(EventId::sample_lost, std::string(tp::to_string(e.kind)) + " on " + where);
      break;
    default:
      break;
  }
  on_event(e);
}

void ComponentBase::set_degraded(bool degraded, std::string_view why) {
  std::lock_guard lock(health_m_);
  LifecycleState from = degraded ? LifecycleState::active : LifecycleState::degraded;
  const LifecycleState to = degraded ? LifecycleState::degraded : LifecycleState::active;
  if (!state_.compare_exchange_strong(from, to)) return;
  raise(degraded ? EventId::degraded : EventId::recovered, why);
  // At once, not at the next period: the state change is what the heartbeat's reader is waiting for.
  if (heartbeat_) heartbeat_->publish_now();
}

std::nullopt_t ComponentBase::log_failure(tp::TopicId topic, const char* what, const tp::Error& e) {
  spdlog::error("configure: {} on {}: {}", what, tp::to_string(topic), e.message());
  return std::nullopt;
}

bool ComponentBase::configure() {
  if (state() != LifecycleState::unconfigured) return false;
  auto p = make_participant(common_, role_, [this](const tp::Event& e) { dispatch_event(e); });
  if (!p) {
    spdlog::error("configure: no participant: {}", p.error().message());
    return false;
  }
  participant_ = std::move(p).value();
  auto hw = make_writer<tp::Heartbeat>();
  if (!hw) return false;
  heartbeat_ = std::make_unique<HeartbeatPublisher>(
      std::move(*hw), [this] { return heartbeat(); },
      std::chrono::milliseconds(static_cast<int>(common_.heartbeat_period_s * 1000.0)));
  auto ew = make_writer<tp::EventReport>();
  if (!ew) return false;
  events_.start(std::move(*ew));
  for (const std::string& line : configuration_) raise(EventId::configuration, line);
  if (!on_configure()) return false;
  state_ = LifecycleState::inactive;
  return true;
}

bool ComponentBase::activate() {
  if (state() != LifecycleState::inactive || !on_activate()) return false;
  state_ = LifecycleState::active;
  heartbeat_->start();
  raise(EventId::activated, std::string(role_) + "/" + common_.instance + " active on " + common_.transport +
                                ", domain " + std::to_string(common_.domain_id));
  return true;
}

bool ComponentBase::deactivate() {
  const LifecycleState s = state();
  if ((s != LifecycleState::active && s != LifecycleState::degraded) || !on_deactivate()) return false;
  state_ = LifecycleState::inactive;
  return true;
}

void ComponentBase::shutdown() {
  if (!participant_) return;
  on_stop_intake();
  {
    std::lock_guard lock(health_m_);
    state_ = LifecycleState::finalized;
  }
  raise(EventId::finalized, std::string(role_) + "/" + common_.instance + " shutting down");
  if (heartbeat_) {
    heartbeat_->stop();
    heartbeat_->publish_now();
  }
  heartbeat_.reset();
  events_.stop();  // what is queued is written first
  on_release();
  participant_.reset();
}

int ComponentBase::run(Shutdown& shutdown) {
  while (!shutdown.wait_for(std::chrono::seconds(1))) {
  }
  return 0;
}

tp::Heartbeat ComponentBase::heartbeat() const {
  tp::Heartbeat hb = base_heartbeat(role_, common_, std::string(to_string(state())), started_, participant_.get());
  fill_heartbeat(hb);
  return hb;
}

}  // namespace poinsot::component
