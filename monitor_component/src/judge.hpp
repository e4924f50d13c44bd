// The monitor's decision, without DDS, printing or files: given a followed manoeuvre (request, status, profile and
// the telemetry rows), evaluate the profile's law with poinsot::solver at every row and decide PASS or FAIL.
// A manoeuvre stopped by a ManeuverCommand (cancel or abort) is judged on its hold instead (judge_stop): after the
// stop the attitude must stay where it was and the rate and commanded acceleration be zero.
// The monitor component (monitor.hpp) feeds it and prints and writes what it returns; tests drive it directly
// (tests/tester, label `tester`).
//
// Contract: judge() allocates (a sort buffer), is deterministic and thread-compatible.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/messages.hpp"

namespace poinsot::monitor {

struct Row {
  double t_s = 0.0;
  transport::AttitudeTelemetry tm;
  solver::KinematicState ref;     ///< the monitor's own evaluation of the law at t_s
  double error_rad = 0.0;         ///< angle between the flown q and the monitor's reference
  double ref_mismatch_rad = 0.0;  ///< angle between the sim's q_ref and the monitor's
};

/// A row's time since the profile's epoch: the sim's exact flight_t_s (t_s, ~1.8e9 s of UNIX time, resolves only
/// 0.24 us, which at 0.01 rad/s is ~1e-9 rad of reference), or t_s - epoch for a row without a request id.
[[nodiscard]] inline double flight_time(const transport::AttitudeTelemetry& tm, const transport::ReferenceProfile& p) {
  return tm.request_id.empty() ? tm.t_s - p.epoch_s : tm.flight_t_s;
}

struct Manoeuvre {
  std::string spacecraft_id, request_id;
  std::optional<transport::ManeuverRequest> request;
  std::optional<transport::ManeuverStatus> status;
  std::optional<transport::ReferenceProfile> profile_msg;
  std::optional<solver::Profile> profile;
  std::chrono::steady_clock::time_point first_seen{}, request_at{}, status_at{};
  std::vector<Row> rows;
  std::optional<transport::ManeuverCommand> stop_command;  ///< the cancel or abort that named it
  std::optional<transport::ManeuverStatus> accepted;       ///< the planner's accepted status, when seen
  std::vector<transport::AttitudeTelemetry> hold_rows;     ///< idle telemetry after the stop
  bool complete = false, judged = false, missing_flagged = false, progress_printed[4] = {false, false, false, false};
  bool watched = false;                   ///< in the monitor's list of manoeuvres poll() looks at
  std::size_t seen_index = 0;             ///< first-seen order among the monitor's manoeuvres
  std::optional<nlohmann::json> verdict;  ///< as the summary file shows it (with the files written)
};

struct JudgeLimits {
  double terminal_error_bound_arcsec = 1.0;  ///< PASS bound on the terminal attitude error
  double reference_tolerance_rad = 1e-6;     ///< the sim's q_ref against the monitor's own evaluation of the law
  double hold_tolerance_rad = 1e-9;          ///< a hold's attitude drift and rate (kinematic sim: exactly still)
};

/// The manoeuvre against its actuator limits (the request's when the monitor saw it, else those the profile
/// carries): the monitor's own dense check of the law (solver::check_limits with the profile's inertia) and the
/// peaks of what was flown (telemetry's commanded torque, rate and acceleration at the samples).
struct LimitVerdict {
  bool judged = false;  ///< a limit was given
  bool ok = true;       ///< every given limit holds, on the law and as flown
  solver::ActuatorLimits limits{};
  std::string worst;                           ///< the limit with the largest peak/limit ratio (law or flown)
  double worst_ratio = 0.0;                    ///< its peak / limit
  solver::Vec3 law_peak_torque_Nm{0, 0, 0};    ///< max |M_i| of the law over [0, T] (needs the inertia)
  solver::Vec3 flown_peak_torque_Nm{0, 0, 0};  ///< max |torque_cmd_i| over the telemetry
  double law_peak_rate_rad_s = 0.0, flown_peak_rate_rad_s = 0.0;
  double law_peak_accel_rad_s2 = 0.0, flown_peak_accel_rad_s2 = 0.0;
};

struct Verdict {
  std::string spacecraft_id, request_id;
  bool pass = false;
  std::string method;
  double J_rad2_s3 = 0.0, J_nd = 0.0, T_s = 0.0, peak_eps_rad_s2 = 0.0;
  double solve_time_us = -1.0;      ///< -1: no status seen
  double status_latency_ms = -1.0;  ///< request to status as the monitor saw them; -1: not measured
  std::size_t telemetry_samples = 0;
  long telemetry_lost_estimate = 0;  ///< from the median sample spacing
  double peak_tracking_error_arcsec = 0.0;
  double reference_mismatch_rad = 0.0;
  double terminal_attitude_error_arcsec = 0.0;
  double terminal_rate_error_rad_s = 0.0;
  double terminal_error_bound_arcsec = 0.0;
  bool against_request = false;            ///< terminal error against the request's qT, ωT (else the profile's end)
  double first_t_s = 0.0, last_t_s = 0.0;  ///< telemetry span
  bool vehicle = false;                    ///< the profile carries an inertia
  double J_torque_N2m2s = 0.0;             ///< the monitor's own ∫|M|² dt of the law (with a vehicle)
  bool min_T = false;
  std::string binding_limit;
  LimitVerdict limit;
  // A stopped manoeuvre (outcome "cancelled" or "aborted"; "completed" otherwise, and these stay zero).
  std::string outcome = "completed";
  std::string command_id;     ///< the stopping command
  bool flown = true;          ///< telemetry of it was seen before the stop
  double stopped_at_s = 0.0;  ///< mission clock of the first hold sample [s]
  std::size_t hold_samples = 0;
  transport::Quaternion hold_q{1.0, 0.0, 0.0, 0.0};
  double hold_drift_rad = 0.0;   ///< largest angle between a hold sample's q and the first
  double hold_rate_rad_s = 0.0;  ///< largest |ω| while holding
  double hold_eps_rad_s2 = 0.0;  ///< largest |ε_cmd| while holding
};

/// Peaks flown above a limit by less than this (relative) are rounding: the sim's rate is integrated, the law's is
/// exact, and a minimum-T profile sits on its binding limit.
inline constexpr double kFlownLimitTolerance = 1e-9;

/// Evaluates the law at each row (fills Row::ref, error_rad, ref_mismatch_rad) and decides. Requires m.profile,
/// m.profile_msg and at least one row.
[[nodiscard]] Verdict judge(Manoeuvre& m, const JudgeLimits& limits);

/// The verdict of a manoeuvre that m.stop_command stopped: the flown part as judge() sees it (when there is one),
/// then the hold. PASS when the hold drift and rate are within hold_tolerance_rad (and the flown part's reference
/// matched), or when it was never flown. The terminal fields are -1 (not applicable).
[[nodiscard]] Verdict judge_stop(Manoeuvre& m, const JudgeLimits& limits);

/// The verdict as the summary JSON carries it (field names are a public contract: docs/monitor.md).
[[nodiscard]] nlohmann::json to_json(const Verdict& v);

}  // namespace poinsot::monitor
