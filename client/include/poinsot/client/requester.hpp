// The requester side of the planner, written once: `poinsot request`, bench_fleet_load and the tests use it.
//
// Delivery (docs/planner.md): requests are volatile, so one written while no planner listens, or to a planner that
// is killed before answering, is lost. A Requester therefore
//  - waits for the planner to match its writer and its readers (wait_for_planner);
//  - probes (probe): a writer can report the match before the planner's reader has matched it back, and samples
//    written in that window are dropped by the planner's volatile reader (Fast DDS drops them all, Cyclone mostly
//    not). Nothing observable closes that window, so the first request is re-sent with a doubling period (20 ms up
//    to the re-send period, same id) until any status of ours arrives;
//  - re-sends every request that has no status yet, with the same request_id (resend_due, ResendPolicy); the
//    planner answers each id once (it de-duplicates), also after a restart;
//  - collects one answer per request: the first final status (later ones are counted as duplicates) and the newest
//    profile, keyed by (spacecraft_id, request_id), ignoring everyone else's (statuses are transient-local). The
//    planner's `accepted` status is not an answer (it is recorded apart, and ends a probe); a `cancelled` status
//    after the answer (a ManeuverCommand) is a change of it, recorded in `latest`, not a second answer;
//  - ends each answered request's DDS instance (end_answered, also called by resend_due): every request is its own
//    instance of the request topic, and a reader keeps an instance as long as a writer has it registered, so a
//    requester that stays alive (a ground station connected for days) would make the planner's, the simulator's and
//    the monitor's request readers grow by one instance per request ever sent. Once the first final status has
//    arrived the request instance is unregistered (and so disposed: the request is finished; readers see no
//    callback, a reader that has not taken the sample yet still gets it). On Fast DDS only once every planner has
//    acknowledged the request's newest sample (Writer::acknowledgement): a volatile Fast DDS 2.9 writer that
//    unregisters an unacknowledged instance walks its history in check_acked_status (docs/transport.md); Cyclone
//    cannot tell (unknown) and there the status arriving is taken as enough. Fast DDS can tell a volatile writer's
//    acknowledgement only for all its samples at once, which a writer that never pauses for a heartbeat round
//    (a fleet) never reaches, so requests go out on two writers taking turns (kRotatePeriod): the one off duty
//    goes quiet, is acknowledged within a heartbeat period, and ends its answered instances. A spacecraft whose
//    request is still unanswered on one writer stays on it, so that its requests keep their order;
//  - sends commands (send_command: cancel, abort) on a writer created on first use.
//
// Threading: the reader callbacks run on middleware threads and update the records under a mutex; add, send,
// probe, resend_due and collect are for one thread (the requester's loop); inspect() and counters() are
// thread-safe. Allocates (records, maps) and blocks only where said.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "poinsot/client/interrupts.hpp"
#include "poinsot/transport/transport.hpp"

namespace poinsot::client {

using Clock = std::chrono::steady_clock;

/// DDS Security from the command-line trio every requester offers (--security-dir, --security-identity,
/// --security-log): the files of `identity` in `dir` (transport::security_from_dir); empty dir = off.
[[nodiscard]] transport::SecurityOptions security_from_flags(const std::string& dir, const std::string& identity,
                                                             const std::string& log_file);

struct RequesterOptions {
  transport::Backend backend = transport::Backend::fastdds;
  transport::ParticipantOptions participant;  ///< domain, name, vendor XML, security
  /// Called (on the sending thread) when a write fails; the request still counts as sent. Optional.
  std::function<void(const transport::ManeuverRequest&, const transport::Error&)> on_write_error;
};

/// What one request's re-sends wait for.
struct ResendPolicy {
  Clock::duration period = std::chrono::seconds(1);
  /// true (one burst, `poinsot request`): while statuses keep arriving the planner is alive and busy and a re-send
  /// only adds load, so an unanswered request is re-sent when no status at all arrived for a period (planner dead,
  /// restarting, or the request lost), or after ten periods regardless. false (a fleet, whose fresh statuses never
  /// stop): whenever a request waited a period since its last send.
  bool only_when_quiet = true;
};

/// One request and what came back for it.
struct Tracked {
  transport::ManeuverRequest request;
  std::size_t order = 0;  ///< among this requester's requests for the same spacecraft, in add() order
  int sends = 0;          ///< 1 + re-sends; 0 = not sent yet
  Clock::time_point first_sent{};
  Clock::time_point last_sent{};
  std::optional<transport::ManeuverStatus> status;  ///< the first final status received (the answer)
  std::optional<transport::ManeuverStatus> latest;  ///< the newest final status (cancelled after ok, ...)
  std::optional<Clock::time_point> accepted_at;     ///< when the planner's accepted status arrived
  Clock::time_point status_at{};
  double status_unix_s = 0.0;  ///< system clock when the first status arrived
  int statuses = 0;  ///< final status samples received for it (more than one: duplicates; a cancellation excluded)
  std::optional<transport::ReferenceProfile> profile;  ///< the newest received
  int profiles = 0;
  std::uint8_t writer = 0;  ///< which of the two request writers sends it (set by its first send)
};

struct Counters {
  std::uint64_t status_samples = 0;    ///< of our requests, final ones
  std::uint64_t accepted_samples = 0;  ///< of our requests, `accepted`
  std::uint64_t profile_samples = 0;   ///< of our requests
  std::uint64_t resends = 0;           ///< writes of a request already sent (probe re-sends included)
  std::uint64_t write_errors = 0;
  std::uint64_t ended = 0;       ///< answered request instances unregistered (end_answered)
  std::uint64_t end_errors = 0;  ///< unregistrations the writer refused (the instance stays; not retried)
};

enum class Outcome : std::uint8_t { done, deadline, interrupted };

class Requester {
 public:
  using Handle = std::size_t;

  /// What inspect() shows: the records and the counters, under the lock.
  struct View {
    const std::vector<Tracked>& requests;
    const Counters& counters;
    const std::map<std::string, std::size_t>& newest_profile_order;
    /// A later request of ours for the same spacecraft already has its profile (keep-last 1 per spacecraft: this
    /// one's profile may never arrive, and is no longer current).
    [[nodiscard]] bool superseded(Handle h) const;
  };

  /// Participant, status and profile readers, the two request writers. Errors: the participant's, or
  /// entity_creation_failed "cannot create the DDS endpoints". Blocks during middleware start-up.
  [[nodiscard]] static transport::Result<std::unique_ptr<Requester>> create(RequesterOptions options);
  ~Requester();
  Requester(const Requester&) = delete;
  Requester& operator=(const Requester&) = delete;

  [[nodiscard]] transport::Backend backend() const noexcept { return backend_; }

  /// Registers a request (not sent). Requests added under the same (spacecraft_id, request_id) share the answer.
  Handle add(transport::ManeuverRequest request);
  /// Blocks (polling) until a planner's reader matched both request writers and planner writers matched the status
  /// and profile readers; false on timeout.
  [[nodiscard]] bool wait_for_planner(Clock::duration timeout) const;
  /// Writes the request now (a re-send when already sent).
  void send(Handle h);
  /// Sends `h`, then re-sends it with a period doubling from 20 ms up to `max_period` until any status of ours
  /// arrives (done), `deadline` passes or an interrupt arrives (`interrupts` may be null: none). Blocks.
  Outcome probe(Handle h, Clock::duration max_period, Clock::time_point deadline, Interrupts* interrupts);
  /// Re-sends every sent request without a status that `policy` says is due at `now`; returns how many. Ends the
  /// answered requests' instances first (end_answered without waiting).
  std::size_t resend_due(const ResendPolicy& policy, Clock::time_point now);
  /// Ends (unregisters and disposes) the request instances of answered requests, oldest answer first, as long as
  /// the writer reports their newest sample acknowledged (or cannot tell); stops at the first one still pending.
  /// With `wait` > 0 it polls every 5 ms for up to `wait` until none is left (the end of a short-lived requester);
  /// 0 never blocks beyond the writes, at most kEndBatch of them per call. Returns how many it ended.
  std::size_t end_answered(Clock::duration wait = Clock::duration::zero());
  /// Answered requests whose instance is not ended yet.
  [[nodiscard]] std::size_t answered_not_ended() const;
  /// Unregistrations per writer and end_answered() call without waiting: keeps resend_due's loop short.
  static constexpr std::size_t kEndBatch = 256;
  /// How long each request writer is on duty before the other takes over (see the top of this file).
  static constexpr Clock::duration kRotatePeriod = std::chrono::seconds(1);
  /// Sent requests without a status yet.
  [[nodiscard]] std::size_t outstanding();
  /// Until `done(view)` holds (checked under the lock), `deadline` passes or an interrupt arrives: re-sends per
  /// `policy`, polling every 20 ms (`interrupts` may be null). Blocks.
  Outcome collect(const ResendPolicy& policy, Clock::time_point deadline, Interrupts* interrupts,
                  const std::function<bool(const View&)>& done);

  /// Calls f(view) under the lock and returns its result. Thread-safe; f must not call back into the Requester.
  template <class F>
  decltype(auto) inspect(F&& f) const {
    std::lock_guard lock(m_);
    return f(View{tracked_, counters_, newest_profile_order_});
  }
  [[nodiscard]] Counters counters() const;

  /// Writes `command` (a writer is created on first use; it waits up to `match_timeout` for a first reader and
  /// then until the matches settle, 300 ms without a new one), then the same command again after 0.1, 0.3, 0.7 and
  /// 1.5 s: a fresh writer's first samples can be lost (as for requests), and receivers act on a command_id once.
  /// Blocks about 2 s. Error: the writer's (bound_exceeded, ...).
  [[nodiscard]] transport::Status send_command(const transport::ManeuverCommand& command,
                                               Clock::duration match_timeout);
  /// The participant, for a tool's own extra readers (telemetry for --from-telemetry).
  [[nodiscard]] transport::Participant& participant() noexcept { return *participant_; }

 private:
  explicit Requester(RequesterOptions options);
  void on_status(const transport::ManeuverStatus& s);
  void on_profile(const transport::ReferenceProfile& p);
  void write(Handle h);

  RequesterOptions options_;
  transport::Backend backend_;
  mutable std::mutex m_;
  std::vector<Tracked> tracked_;
  std::map<std::string, std::vector<Handle>> index_;         // spacecraft + '\x1f' + request id -> records
  std::map<std::string, std::size_t> order_;                 // per spacecraft: requests added so far
  std::map<std::string, std::size_t> newest_profile_order_;  // per spacecraft: 1 + order of the newest profile
  std::vector<Handle> unanswered_;                           // sent, no status yet (re-send candidates)
  std::deque<Handle> to_end_[2];  // per writer: answered, instance not ended yet, one handle per key, answer order
  std::map<std::string, int> unanswered_on_[2];  // per writer: spacecraft -> its sent requests without a status
  std::uint8_t on_duty_ = 0;                     // the writer first sends go to
  Clock::time_point on_duty_since_{};
  Counters counters_;
  std::uint64_t seen_status_samples_ = 0;
  std::optional<Clock::time_point> last_status_progress_;
  // Last: destroyed first, so no callback runs into the state above.
  std::unique_ptr<transport::Participant> participant_;
  std::optional<transport::Reader<transport::ManeuverStatus>> status_reader_;
  std::optional<transport::Reader<transport::ReferenceProfile>> profile_reader_;
  std::optional<transport::Writer<transport::ManeuverRequest>> writers_[2];
  std::optional<transport::Writer<transport::ManeuverCommand>> command_writer_;
};

/// Percentile q (0..1, nearest rank) of `v`; 0 for an empty vector. For the requesters' latency figures.
[[nodiscard]] double percentile(std::vector<double> v, double q);

}  // namespace poinsot::client
