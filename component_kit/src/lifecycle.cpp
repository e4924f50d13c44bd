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
  }
  return "unknown";
}

ComponentBase::ComponentBase(const char* role, CommonOptions common) : role_(role), common_(std::move(common)) {}

void ComponentBase::on_event(const tp::Event& e) {
  if (e.kind == tp::EventKind::offered_incompatible_qos || e.kind == tp::EventKind::requested_incompatible_qos) {
    spdlog::error("incompatible QoS on {}: {} ({})", tp::to_string(e.topic), tp::to_string(e.kind), e.detail);
  } else if (e.kind == tp::EventKind::invalid_sample || e.kind == tp::EventKind::callback_failed) {
    spdlog::warn("{} on {}: {}", tp::to_string(e.kind), tp::to_string(e.topic), e.detail);
  }
}

std::nullopt_t ComponentBase::log_failure(tp::TopicId topic, const char* what, const tp::Error& e) {
  spdlog::error("configure: {} on {}: {}", what, tp::to_string(topic), e.message());
  return std::nullopt;
}

bool ComponentBase::configure() {
  if (state() != LifecycleState::unconfigured) return false;
  auto p = make_participant(common_, role_, [this](const tp::Event& e) { on_event(e); });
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
  if (!on_configure()) return false;
  state_ = LifecycleState::inactive;
  return true;
}

bool ComponentBase::activate() {
  if (state() != LifecycleState::inactive || !on_activate()) return false;
  state_ = LifecycleState::active;
  heartbeat_->start();
  return true;
}

bool ComponentBase::deactivate() {
  if (state() != LifecycleState::active || !on_deactivate()) return false;
  state_ = LifecycleState::inactive;
  return true;
}

void ComponentBase::shutdown() {
  if (!participant_) return;
  on_stop_intake();
  state_ = LifecycleState::finalized;
  if (heartbeat_) {
    heartbeat_->stop();
    heartbeat_->publish_now();
  }
  heartbeat_.reset();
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
