#include "monitor.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "poinsot/transport/profile_codec.hpp"

namespace poinsot::monitor {

namespace tp = poinsot::transport;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {
constexpr double kArcsecPerRad = 206264.80624709636;
constexpr std::size_t kMaxLoggedEvents = 1000;  // in the summary; all are counted and printed
using component::EventId;

// Whether poll() has anything to do for `m`: a request awaiting its answer, a stop to judge, a flight to follow.
// When not, only a new sample for it can change that, and every one watches it again (Monitor::get).
bool needs_poll(const Manoeuvre& m) {
  return (m.request && !m.status && !m.missing_flagged) || (m.stop_command && !m.judged) ||
         (m.profile_msg && !m.rows.empty() && !m.judged);
}

double seconds_since(Clock::time_point t, Clock::time_point now) {
  return std::chrono::duration<double>(now - t).count();
}
std::string key_of(const std::string& sc, const std::string& rid) {
  return sc + '/' + rid;
}
}  // namespace

Monitor::Monitor(component::CommonOptions common, MonitorConfig config)
    : ComponentBase("monitor", std::move(common)), config_(std::move(config)), tty_(isatty(STDOUT_FILENO) == 1) {}

Monitor::~Monitor() {
  try {
    shutdown();
  } catch (const std::exception& e) {  // writing the summary can throw; a destructor must not
    std::fprintf(stderr, "monitor: shutdown: %s\n", e.what());
  }
}

bool Monitor::on_configure() {
  request_reader_ = make_reader<tp::ManeuverRequest>([this](const tp::ManeuverRequest& r) { on_request(r); });
  status_reader_ = make_reader<tp::ManeuverStatus>([this](const tp::ManeuverStatus& s) { on_status(s); });
  profile_reader_ = make_reader<tp::ReferenceProfile>([this](const tp::ReferenceProfile& m) { on_profile(m); });
  telemetry_reader_ = make_reader<tp::AttitudeTelemetry>([this](const tp::AttitudeTelemetry& t) { on_telemetry(t); });
  heartbeat_reader_ = make_reader<tp::Heartbeat>([this](const tp::Heartbeat& h) { on_heartbeat(h); });
  command_reader_ = make_reader<tp::ManeuverCommand>([this](const tp::ManeuverCommand& c) { on_command(c); });
  event_reader_ = make_reader<tp::EventReport>([this](const tp::EventReport& e) { on_event_report(e); });
  if (!command_reader_ || !request_reader_ || !status_reader_ || !profile_reader_ || !telemetry_reader_ ||
      !heartbeat_reader_ || !event_reader_) {
    return false;
  }
  if (!config_.output_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config_.output_dir, ec);
    if (ec) spdlog::warn("cannot create {}: {}", config_.output_dir, ec.message());
  }
  spdlog::info("configured: transport {}, domain {}, output {}", common().transport, common().domain_id,
               config_.output_dir.empty() ? "none" : config_.output_dir);
  return true;
}

int Monitor::run(component::Shutdown& shutdown) {
  while (!shutdown.wait_for(std::chrono::milliseconds(100)) && poll()) {
  }
  return 0;
}

void Monitor::on_stop_intake() {
  command_reader_.reset();
  event_reader_.reset();
  heartbeat_reader_.reset();
  telemetry_reader_.reset();
  profile_reader_.reset();
  status_reader_.reset();
  request_reader_.reset();
}

void Monitor::on_release() {
  write_summary();
}

Manoeuvre& Monitor::get(const std::string& sc, const std::string& rid) {
  const std::string key = key_of(sc, rid);
  auto [it, inserted] = manoeuvres_.try_emplace(key);
  if (inserted) {
    it->second.spacecraft_id = sc;
    it->second.request_id = rid;
    it->second.first_seen = Clock::now();
    it->second.seen_index = order_.size();
    order_.push_back(key);
  }
  watch(it->second);
  return it->second;
}

// std::map nodes do not move, so the pointers stay valid; nothing is erased from manoeuvres_.
void Monitor::watch(Manoeuvre& m) {
  if (!m.watched) {
    m.watched = true;
    watched_.push_back(&m);
  }
}

void Monitor::alarm(std::string text) {
  std::printf("ALARM: %s\n", text.c_str());
  std::fflush(stdout);
  alarms_.push_back(std::move(text));
}

void Monitor::on_request(const tp::ManeuverRequest& r) {
  std::lock_guard lock(m_);
  ++n_requests_;
  Manoeuvre& m = get(r.spacecraft_id, r.request_id);
  if (!m.request) {
    m.request = r;
    m.request_at = Clock::now();
  }
}

void Monitor::on_status(const tp::ManeuverStatus& s) {
  std::lock_guard lock(m_);
  Manoeuvre& m = get(s.spacecraft_id, s.request_id);
  if (s.code == tp::StatusCode::accepted) {  // not an answer: the final one follows
    ++n_accepted_;
    if (!m.accepted) m.accepted = s;
    return;
  }
  ++n_statuses_;  // final ones: "statuses" kept its meaning
  if (s.code == tp::StatusCode::cancelled && m.status && m.status->code != tp::StatusCode::cancelled) {
    // A command stopped an answered request: a change of its answer, not a second one.
    ++n_cancelled_;
    m.status = s;
    std::printf("[%s] %s: now cancelled by the planner: %s %s\n", s.spacecraft_id.c_str(), s.request_id.c_str(),
                s.error_code.c_str(), s.error_message.c_str());
    std::fflush(stdout);
    return;
  }
  if (m.status) return;  // transient-local re-delivery
  if (s.code == tp::StatusCode::cancelled) ++n_cancelled_;
  m.status = s;
  m.status_at = Clock::now();
  if (m.missing_flagged) {
    std::printf("late status for %s: %s\n", s.request_id.c_str(), std::string(tp::to_string(s.code)).c_str());
  }
  // One line per answer, also when this monitor never saw the request (it joined after it was sent, or the request
  // did not reach it): whoever reads the output can count answers by lines.
  std::printf("[%s] %s: %s%s%s%s (solve %.0f us", s.spacecraft_id.c_str(), s.request_id.c_str(),
              std::string(tp::to_string(s.code)).c_str(), s.error_code.empty() ? "" : " ", s.error_code.c_str(),
              s.error_message.empty() ? "" : (": " + s.error_message).c_str(), s.solve_time_us);
  if (m.request) {
    std::printf(", answered in %.1f ms)\n",
                std::chrono::duration<double, std::milli>(m.status_at - m.request_at).count());
  } else {
    std::printf(", request not seen)\n");
  }
  std::fflush(stdout);
}

void Monitor::on_profile(const tp::ReferenceProfile& p) {
  std::lock_guard lock(m_);
  ++n_profiles_;
  Manoeuvre& m = get(p.spacecraft_id, p.request_id);
  auto profile = tp::to_solver_profile(p);
  if (!profile) {
    alarm("profile " + p.request_id + " is not a valid law: " + std::string(profile.error().message()));
    return;
  }
  m.profile_msg = p;
  m.profile = profile.value();
}

void Monitor::on_command(const tp::ManeuverCommand& c) {
  std::lock_guard lock(m_);
  ++n_commands_;
  std::printf("[%s] command %s from %s: %s%s%s\n", c.spacecraft_id.c_str(), c.command_id.c_str(), c.requester.c_str(),
              std::string(tp::to_string(c.kind)).c_str(), c.target_request_id.empty() ? "" : " ",
              c.target_request_id.c_str());
  std::fflush(stdout);
  if (c.kind == tp::CommandKind::cancel) {
    Manoeuvre& m = get(c.spacecraft_id, c.target_request_id);
    if (!m.stop_command && !m.judged) m.stop_command = c;
    return;
  }
  // Abort: whatever of that spacecraft is flying or still to fly.
  for (auto& [key, m] : manoeuvres_) {
    if (m.spacecraft_id == c.spacecraft_id && !m.judged && !m.complete && !m.stop_command && m.profile_msg) {
      m.stop_command = c;
      watch(m);
    }
  }
}

void Monitor::on_telemetry(const tp::AttitudeTelemetry& t) {
  std::lock_guard lock(m_);
  ++n_telemetry_;
  if (t.request_id.empty()) {  // idle sim: holding after a stop, or waiting
    idle_t_s_[t.spacecraft_id] = t.t_s;
    for (Manoeuvre* m : watched_) {  // a stopped, unjudged manoeuvre is watched (needs_poll)
      if (m->spacecraft_id == t.spacecraft_id && m->stop_command && !m->judged && !m->rows.empty() &&
          t.t_s > m->rows.back().t_s) {
        m->hold_rows.push_back(t);
      }
    }
    return;
  }
  Manoeuvre& m = get(t.spacecraft_id, t.request_id);
  if (m.complete) return;
  if (!m.rows.empty() && m.rows.back().t_s == t.t_s) return;  // the repeated terminal sample
  m.rows.push_back(Row{t.t_s, t, {}, 0.0, 0.0});
  if (m.profile_msg && flight_time(t, *m.profile_msg) + 1e-9 >= m.profile_msg->T_s) m.complete = true;
}

void Monitor::on_heartbeat(const tp::Heartbeat& h) {
  std::lock_guard lock(m_);
  ++n_heartbeats_;
  const std::string key = h.component_name + "/" + h.instance_name;
  auto [it, inserted] = peers_.try_emplace(key);
  Peer& peer = it->second;
  if (inserted) spdlog::info("{} seen ({}, {})", key, h.lifecycle_state, h.transport);
  if (peer.lost) {
    // Flushed at once: a harness watching stdout must see the recovery when it happens, not with the next line.
    std::printf("%s alive again (%s)\n", key.c_str(), h.lifecycle_state.c_str());
    std::fflush(stdout);
    raise(EventId::peer_alive, key + " alive again (" + h.lifecycle_state + ")");
  }
  if (h.lifecycle_state == "degraded" && peer.last.lifecycle_state != "degraded") {
    std::printf("%s degraded\n", key.c_str());
    std::fflush(stdout);
    raise(EventId::peer_degraded, key + " reports degraded");
  } else if (!inserted && peer.last.lifecycle_state == "degraded" && h.lifecycle_state == "active") {
    std::printf("%s active again\n", key.c_str());
    std::fflush(stdout);
  }
  if (h.foreign_schema > peer.last.foreign_schema) {
    std::printf("%s counts %llu foreign-schema sample(s)\n", key.c_str(),
                static_cast<unsigned long long>(h.foreign_schema));
    std::fflush(stdout);
  }
  if (h.incompatible_qos > peer.last.incompatible_qos) {
    ++incompatible_qos_;
    alarm(key + " reports " + std::to_string(h.incompatible_qos) + " incompatible-QoS event(s)");
  }
  if (h.lifecycle_state == "finalized" && peer.last.lifecycle_state != "finalized") {
    std::printf("%s finalized cleanly (received %llu, answered %llu, rejected %llu, failed %llu)\n", key.c_str(),
                static_cast<unsigned long long>(h.received), static_cast<unsigned long long>(h.answered),
                static_cast<unsigned long long>(h.rejected), static_cast<unsigned long long>(h.failed));
    std::fflush(stdout);
  }
  peer.last = h;
  peer.at = Clock::now();
  peer.lost = false;
}

void Monitor::on_event_report(const tp::EventReport& e) {
  std::lock_guard lock(m_);
  ++events_by_severity_.at(static_cast<std::size_t>(e.severity));
  // One line per event on stdout (what an operator watches) and in the log.
  std::printf("EVENT %s %s/%s #%u %s: %s\n", std::string(tp::to_string(e.severity)).c_str(), e.component_name.c_str(),
              e.instance_name.c_str(), e.event_id, e.event_name.c_str(), e.text.c_str());
  std::fflush(stdout);
  spdlog::info("event from {}/{} #{} {} ({}, seq {}): {}", e.component_name, e.instance_name, e.event_id, e.event_name,
               tp::to_string(e.severity), e.event_sequence, e.text);
  if (event_log_.size() < kMaxLoggedEvents) {
    event_log_.push_back({{"component", e.component_name},
                          {"instance", e.instance_name},
                          {"severity", std::string(tp::to_string(e.severity))},
                          {"id", e.event_id},
                          {"name", e.event_name},
                          {"text", e.text},
                          {"time_s", e.time_s},
                          {"sequence", e.event_sequence}});
  }
}

void Monitor::on_event(const tp::Event& e) {
  std::lock_guard lock(m_);
  switch (e.kind) {
    case tp::EventKind::offered_incompatible_qos:
    case tp::EventKind::requested_incompatible_qos:
      ++incompatible_qos_;
      alarm(std::string(tp::to_string(e.kind)) + " on " + std::string(tp::to_string(e.topic)) + " (" + e.detail + ")");
      break;
    case tp::EventKind::requested_deadline_missed:
      deadline_missed_ += static_cast<std::uint64_t>(std::max(1, e.count_change));
      std::printf("deadline missed on %s (total %d)\n", std::string(tp::to_string(e.topic)).c_str(), e.total_count);
      std::fflush(stdout);
      break;
    case tp::EventKind::liveliness_changed:
      spdlog::info("liveliness changed on {}: {} ({:+d})", tp::to_string(e.topic), e.detail, e.count_change);
      break;
    default:
      break;
  }
}

void Monitor::poll_one(Manoeuvre& m, Clock::time_point now) {
  if (m.request && !m.status && !m.missing_flagged && seconds_since(m.request_at, now) > config_.status_timeout_s) {
    m.missing_flagged = true;
    ++missing_status_;
    alarm("missing answer: no status for request " + m.request_id + " after " +
          std::to_string(config_.status_timeout_s) + " s");
    raise(EventId::missing_answer, "no status for request " + m.request_id + " (" + m.spacecraft_id + ") after " +
                                       fmt::format("{:g}", config_.status_timeout_s) + " s");
  }
  if (m.stop_command && !m.judged) {
    // Stopped: judged on a few hold samples; never flown: once the sim's clock passed the epoch without it, or
    // at once when there was no profile at all (cancelled before it was planned).
    constexpr std::size_t kHoldSamples = 5;
    const auto idle = idle_t_s_.find(m.spacecraft_id);
    const bool past_epoch = m.profile_msg && idle != idle_t_s_.end() && idle->second > m.profile_msg->epoch_s + 1.0;
    const bool unplanned = !m.profile_msg && m.status && m.status->code == tp::StatusCode::cancelled;
    if ((!m.rows.empty() && m.hold_rows.size() >= kHoldSamples) || (m.rows.empty() && (past_epoch || unplanned))) {
      judge_stopped(m);
    }
    return;
  }
  if (!m.profile_msg || m.rows.empty() || m.judged) return;
  const double flown_s = flight_time(m.rows.back().tm, *m.profile_msg);
  if (!m.complete && flown_s + 1e-9 >= m.profile_msg->T_s) m.complete = true;
  if (m.complete) {
    judge(m);
    return;
  }
  const double frac = flown_s / m.profile_msg->T_s;
  const double err_arcsec = m.rows.back().tm.attitude_error_rad * kArcsecPerRad;
  if (tty_) {
    std::printf("\r[%s] %s flying: t = %7.2f / %.2f s, tracking error %.3g arcsec   ", m.spacecraft_id.c_str(),
                m.request_id.c_str(), flown_s, m.profile_msg->T_s, err_arcsec);
    std::fflush(stdout);
  } else {
    for (int q = 0; q < 4; ++q) {
      if (!m.progress_printed[q] && frac >= 0.25 * q) {
        m.progress_printed[q] = true;
        std::printf("[%s] %s flying: t = %.2f / %.2f s, tracking error %.3g arcsec\n", m.spacecraft_id.c_str(),
                    m.request_id.c_str(), flown_s, m.profile_msg->T_s, err_arcsec);
        std::fflush(stdout);
      }
    }
  }
}

bool Monitor::poll() {
  std::lock_guard lock(m_);
  const auto now = Clock::now();
  // In first-seen order, as poll() has always printed its verdicts.
  std::sort(watched_.begin(), watched_.end(),
            [](const Manoeuvre* a, const Manoeuvre* b) { return a->seen_index < b->seen_index; });
  std::size_t kept = 0;
  for (Manoeuvre* m : watched_) {
    poll_one(*m, now);
    if (needs_poll(*m)) {
      watched_[kept++] = m;
    } else {
      m->watched = false;
    }
  }
  watched_.resize(kept);
  for (auto& [key, peer] : peers_) {
    if (!peer.lost && peer.last.lifecycle_state != "finalized" &&
        seconds_since(peer.at, now) > config_.liveliness_timeout_s) {
      peer.lost = true;
      ++liveliness_lost_;
      alarm("lost liveliness: " + key + " silent for " + std::to_string(seconds_since(peer.at, now)) + " s");
      raise(EventId::peer_lost, key + fmt::format(" silent for {:.1f} s", seconds_since(peer.at, now)));
    }
  }
  if (config_.exit_after > 0 && verdicts_ >= config_.exit_after) return false;
  if (config_.timeout_s > 0.0 && seconds_since(started_, now) > config_.timeout_s) {
    alarm("monitor timeout after " + std::to_string(config_.timeout_s) + " s with " + std::to_string(verdicts_) +
          " verdict(s)");
    ++failed_verdicts_;
    return false;
  }
  return true;
}

void Monitor::judge(Manoeuvre& m) {
  m.judged = true;
  const Verdict v = poinsot::monitor::judge(m, {config_.terminal_error_bound_arcsec, config_.reference_tolerance_rad});
  json out = to_json(v);
  write_outputs(m, v, out);
  if (tty_) std::printf("\n");
  std::printf("=== verdict %s (%s): %s ===\n", v.request_id.c_str(), v.spacecraft_id.c_str(), v.pass ? "PASS" : "FAIL");
  // The summary JSON keeps -1 for "not measured"; the line says it in words.
  const std::string latency = v.status_latency_ms >= 0.0 ? fmt::format("request->status {:.2f} ms", v.status_latency_ms)
                                                         : "request not seen by the monitor";
  std::printf("  method %s, J = %.6g rad^2/s^3 (J*T^3 = %.6g), T = %g s, solve time %.0f us, %s\n", v.method.c_str(),
              v.J_rad2_s3, v.J_nd, v.T_s, v.solve_time_us, latency.c_str());
  std::printf("  flown: %zu telemetry samples, t = %.3f .. %.3f s (about %ld lost)\n", v.telemetry_samples, v.first_t_s,
              v.last_t_s, v.telemetry_lost_estimate);
  std::printf("  peak tracking error: %.6g arcsec (monitor's own reference); sim vs monitor reference: %.3g rad\n",
              v.peak_tracking_error_arcsec, v.reference_mismatch_rad);
  std::printf("  terminal attitude error: %.6g arcsec (bound %g arcsec, against the %s)\n",
              v.terminal_attitude_error_arcsec, v.terminal_error_bound_arcsec,
              v.against_request ? "request" : "profile end");
  std::printf("  terminal rate error: %.3g rad/s\n", v.terminal_rate_error_rad_s);
  if (v.vehicle) std::printf("  torque energy: J_torque = %.6g N^2 m^2 s\n", v.J_torque_N2m2s);
  if (v.min_T) std::printf("  minimum T: %g s (binding limit %s)\n", v.T_s, v.binding_limit.c_str());
  if (v.limit.judged) {
    const LimitVerdict& l = v.limit;
    std::printf("  limits: %s; worst %s at %.6g of its limit\n", l.ok ? "within" : "EXCEEDED", l.worst.c_str(),
                l.worst_ratio);
    if (l.limits.torque_Nm.maxCoeff() > 0.0) {
      std::printf("  peak torque [N m]: law %.6g %.6g %.6g, flown %.6g %.6g %.6g, limit %g %g %g\n",
                  l.law_peak_torque_Nm.x(), l.law_peak_torque_Nm.y(), l.law_peak_torque_Nm.z(),
                  l.flown_peak_torque_Nm.x(), l.flown_peak_torque_Nm.y(), l.flown_peak_torque_Nm.z(),
                  l.limits.torque_Nm.x(), l.limits.torque_Nm.y(), l.limits.torque_Nm.z());
    }
    if (l.limits.rate_rad_s > 0.0) {
      std::printf("  peak rate: law %.6g, flown %.6g rad/s, limit %g\n", l.law_peak_rate_rad_s, l.flown_peak_rate_rad_s,
                  l.limits.rate_rad_s);
    }
    if (l.limits.accel_rad_s2 > 0.0) {
      std::printf("  peak acceleration: law %.6g, flown %.6g rad/s^2, limit %g\n", l.law_peak_accel_rad_s2,
                  l.flown_peak_accel_rad_s2, l.limits.accel_rad_s2);
    }
  }
  if (out.contains("csv")) {
    std::printf("  wrote %s and %s\n", out["csv"].get<std::string>().c_str(),
                out.value("plot", std::string("no plot")).c_str());
  }
  std::fflush(stdout);
  m.verdict = std::move(out);
  ++verdicts_;
  if (!v.pass) ++failed_verdicts_;
  m.rows.shrink_to_fit();
}

void Monitor::judge_stopped(Manoeuvre& m) {
  m.judged = true;
  const Verdict v =
      poinsot::monitor::judge_stop(m, {config_.terminal_error_bound_arcsec, config_.reference_tolerance_rad});
  json out = to_json(v);
  if (tty_) std::printf("\n");
  std::printf("=== verdict %s (%s): %s ===\n", v.request_id.c_str(), v.spacecraft_id.c_str(), v.pass ? "PASS" : "FAIL");
  if (v.flown) {
    std::printf("  %s by command %s: flown t = %.3f .. %.3f s (%zu samples), peak tracking error %.6g arcsec\n",
                v.outcome.c_str(), v.command_id.c_str(), v.first_t_s, v.last_t_s, v.telemetry_samples,
                v.peak_tracking_error_arcsec);
    std::printf(
        "  hold from t = %.3f s: q = [%.9f, %.9f, %.9f, %.9f], drift %.3g rad, rate %.3g rad/s, eps %.3g rad/s^2 "
        "over %zu samples\n",
        v.stopped_at_s, v.hold_q[0], v.hold_q[1], v.hold_q[2], v.hold_q[3], v.hold_drift_rad, v.hold_rate_rad_s,
        v.hold_eps_rad_s2, v.hold_samples);
  } else {
    std::printf("  %s by command %s before flight: not flown\n", v.outcome.c_str(), v.command_id.c_str());
  }
  std::fflush(stdout);
  m.verdict = std::move(out);
  ++verdicts_;
  if (!v.pass) ++failed_verdicts_;
}

int Monitor::exit_code() const {
  std::lock_guard lock(m_);
  return (failed_verdicts_ == 0 && missing_status_ == 0 && incompatible_qos_ == 0) ? 0 : 1;
}

void Monitor::fill_heartbeat(tp::Heartbeat& hb) const {
  std::lock_guard lock(m_);
  hb.received = n_requests_;
  hb.answered = static_cast<std::uint64_t>(verdicts_);
  hb.failed = static_cast<std::uint64_t>(failed_verdicts_);
  hb.rejected = missing_status_;
}

void Monitor::write_summary() const {
  if (config_.summary_file.empty()) return;
  std::lock_guard lock(m_);
  json out = {{"counts",
               {{"requests", n_requests_},
                {"statuses", n_statuses_},
                {"profiles", n_profiles_},
                {"telemetry", n_telemetry_},
                {"heartbeats", n_heartbeats_},
                {"manoeuvres_seen", manoeuvres_.size()},
                {"verdicts", verdicts_},
                {"failed_verdicts", failed_verdicts_},
                {"missing_status", missing_status_},
                {"liveliness_lost", liveliness_lost_},
                {"deadline_missed", deadline_missed_},
                {"incompatible_qos", incompatible_qos_},
                {"commands", n_commands_},
                {"accepted", n_accepted_},
                {"cancelled", n_cancelled_},
                {"events_info", events_by_severity_[0]},
                {"events_warning", events_by_severity_[1]},
                {"events_error", events_by_severity_[2]}}},
              {"alarms", alarms_},
              {"events", event_log_},
              {"verdicts", json::array()}};
  for (const std::string& key : order_) {
    const Manoeuvre& m = manoeuvres_.at(key);
    if (m.verdict) out["verdicts"].push_back(*m.verdict);
  }
  std::ofstream(config_.summary_file) << out.dump(2) << '\n';
}

}  // namespace poinsot::monitor
