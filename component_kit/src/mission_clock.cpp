#include "poinsot/component/mission_clock.hpp"

#include <algorithm>
#include <cmath>

namespace poinsot::component {

double MissionClock::unix_now_s() noexcept {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void MissionClock::on_tick(const transport::ClockTick& tick) {
  if (!use_sim_time_ || !std::isfinite(tick.t_s) || !std::isfinite(tick.rate) || tick.rate < 0.0) return;
  std::lock_guard lock(m_);
  tick_ = tick;
  tick_wall_ = std::chrono::steady_clock::now();
}

double MissionClock::now_s() const {
  std::lock_guard lock(m_);
  double t = 0.0;
  if (!use_sim_time_ || !tick_) {
    t = unix_now_s();
  } else {
    const double since_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tick_wall_).count();
    t = tick_->t_s + tick_->rate * since_s;
  }
  last_s_ = std::max(last_s_, t);
  return last_s_;
}

bool MissionClock::has_tick() const {
  std::lock_guard lock(m_);
  return tick_.has_value();
}

}  // namespace poinsot::component
