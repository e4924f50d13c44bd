// The monitor component (docs/monitor.md): watches every topic and follows each manoeuvre through
// request → status → profile → telemetry → completion. It rebuilds the reference from the profile's law with
// poinsot::solver and compares it with the flown attitude; it flags missing answers, deadline misses, lost
// liveliness and incompatible QoS; it prints a live line per manoeuvre and a verdict, and writes CSV + SVG. It prints
// and logs every operator event on poinsot/event (docs/events.md), its own included.
//
// Threading: DDS callbacks append to the tracker under one mutex (allocation there is acceptable in a ground-side
// monitor); poll() runs on the main thread, decides, prints and writes files.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "judge.hpp"
#include "poinsot/component/lifecycle.hpp"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::monitor {

struct MonitorConfig {
  double status_timeout_s = 3.0;             ///< a request without a status after this long is a missing answer
  double liveliness_timeout_s = 3.0;         ///< a component silent this long has lost liveliness
  double terminal_error_bound_arcsec = 1.0;  ///< verdict PASS bound on the terminal attitude error
  double reference_tolerance_rad = 1e-6;     ///< sim's reference vs the monitor's own evaluation
  std::string output_dir = "monitor-out";    ///< CSV and SVG per manoeuvre; empty = none
  std::string plot = "svg";                  ///< svg | none
  int exit_after = 0;                        ///< exit after this many verdicts (0 = until a signal)
  double timeout_s = 0.0;                    ///< give up after this long (0 = never)
  std::string summary_file;                  ///< JSON summary written at exit; empty = none
};

class Monitor final : public component::ComponentBase {
 public:
  Monitor(component::CommonOptions common, MonitorConfig config);
  ~Monitor() override;

  /// Checks timeouts, prints live lines and verdicts. True while the monitor should keep running.
  bool poll();
  /// poll() every 100 ms until it says stop or shutdown is requested.
  int run(component::Shutdown& shutdown) override;
  /// 0 when every verdict passed and no request went unanswered, no QoS was incompatible; 1 otherwise.
  [[nodiscard]] int exit_code() const;
  [[nodiscard]] int exit_status(int /*run_result*/) const override { return exit_code(); }

 private:
  Manoeuvre& get(const std::string& sc, const std::string& rid);           // under m_; watches it
  void watch(Manoeuvre& m);                                                // under m_
  void poll_one(Manoeuvre& m, std::chrono::steady_clock::time_point now);  // under m_
  void on_request(const transport::ManeuverRequest& r);
  void on_status(const transport::ManeuverStatus& s);
  void on_profile(const transport::ReferenceProfile& p);
  void on_telemetry(const transport::AttitudeTelemetry& t);
  void on_command(const transport::ManeuverCommand& c);
  void on_heartbeat(const transport::Heartbeat& h);
  void on_event_report(const transport::EventReport& e);
  void on_event(const transport::Event& e) override;
  bool on_configure() override;
  void on_stop_intake() override;
  void on_release() override;
  void fill_heartbeat(transport::Heartbeat& hb) const override;
  void alarm(std::string text);      // under m_
  void judge(Manoeuvre& m);          // under m_
  void judge_stopped(Manoeuvre& m);  // under m_
  /// CSV and SVG of a judged manoeuvre; adds "csv" and "plot" (the files written) to `verdict_json`.
  void write_outputs(const Manoeuvre& m, const Verdict& v, nlohmann::json& verdict_json) const;
  void write_summary() const;

  MonitorConfig config_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  bool tty_ = false;

  std::optional<transport::Reader<transport::ManeuverRequest>> request_reader_;
  std::optional<transport::Reader<transport::ManeuverStatus>> status_reader_;
  std::optional<transport::Reader<transport::ReferenceProfile>> profile_reader_;
  std::optional<transport::Reader<transport::AttitudeTelemetry>> telemetry_reader_;
  std::optional<transport::Reader<transport::Heartbeat>> heartbeat_reader_;
  std::optional<transport::Reader<transport::ManeuverCommand>> command_reader_;
  std::optional<transport::Reader<transport::EventReport>> event_reader_;

  mutable std::mutex m_;
  std::map<std::string, Manoeuvre> manoeuvres_;  ///< by spacecraft_id + '/' + request_id
  std::vector<std::string> order_;               ///< keys in first-seen order
  /// What poll() looks at: every manoeuvre something happened to since poll() last found nothing to do for it
  /// (needs_poll), so that a poll costs what is in progress, not every manoeuvre this monitor ever saw.
  std::vector<Manoeuvre*> watched_;
  struct Peer {
    transport::Heartbeat last;
    std::chrono::steady_clock::time_point at;
    bool lost = false;
  };
  std::map<std::string, Peer> peers_;  ///< by component/instance
  std::vector<std::string> alarms_;
  std::map<std::string, double> idle_t_s_;  ///< per spacecraft: the newest idle telemetry time [s]
  std::uint64_t n_requests_ = 0, n_statuses_ = 0, n_profiles_ = 0, n_telemetry_ = 0, n_heartbeats_ = 0;
  std::uint64_t n_commands_ = 0, n_accepted_ = 0, n_cancelled_ = 0;
  std::uint64_t missing_status_ = 0, liveliness_lost_ = 0, deadline_missed_ = 0, incompatible_qos_ = 0;
  std::array<std::uint64_t, 3> events_by_severity_{};  ///< events seen on the bus: info, warning, error
  std::vector<nlohmann::json> event_log_;              ///< the first kMaxLoggedEvents of them, for the summary
  int verdicts_ = 0, failed_verdicts_ = 0;
};

}  // namespace poinsot::monitor
