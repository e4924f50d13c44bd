#include "poinsot/client/requester.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

namespace poinsot::client {
namespace {

namespace tp = poinsot::transport;

std::string key_of(const std::string& spacecraft, const std::string& request_id) {
  return spacecraft + '\x1f' + request_id;
}

// Sleeps `d`, through the interrupts when there are any; true when interrupted.
bool pause(Interrupts* interrupts, Clock::duration d) {
  if (interrupts != nullptr) return interrupts->wait(d);
  std::this_thread::sleep_for(d);
  return false;
}

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

tp::SecurityOptions security_from_flags(const std::string& dir, const std::string& identity,
                                        const std::string& log_file) {
  if (dir.empty()) return {};
  tp::SecurityOptions s = tp::security_from_dir(dir, identity);
  s.log_file = log_file;
  return s;
}

bool Requester::View::superseded(Handle h) const {
  const Tracked& t = requests[h];
  const auto n = newest_profile_order.find(t.request.spacecraft_id);
  return n != newest_profile_order.end() && n->second > t.order + 1;
}

Requester::Requester(RequesterOptions options) : options_(std::move(options)), backend_(options_.backend) {}

Requester::~Requester() {
  // Endpoints and participant first: their callbacks use the records.
  command_writer_.reset();
  writers_[0].reset();
  writers_[1].reset();
  profile_reader_.reset();
  status_reader_.reset();
  participant_.reset();
}

tp::Result<std::unique_ptr<Requester>> Requester::create(RequesterOptions options) {
  std::unique_ptr<Requester> r(new Requester(std::move(options)));
  auto participant = tp::make_participant(r->backend_, r->options_.participant);
  if (!participant) return participant.error();
  r->participant_ = std::move(participant).value();
  Requester* self = r.get();
  auto sr =
      r->participant_->create_reader<tp::ManeuverStatus>([self](const tp::ManeuverStatus& s) { self->on_status(s); });
  auto pr = r->participant_->create_reader<tp::ReferenceProfile>(
      [self](const tp::ReferenceProfile& p) { self->on_profile(p); });
  auto w0 = r->participant_->create_writer<tp::ManeuverRequest>();
  auto w1 = r->participant_->create_writer<tp::ManeuverRequest>();
  if (!sr || !pr || !w0 || !w1) {
    return tp::Error(tp::ErrorCode::entity_creation_failed, "cannot create the DDS endpoints");
  }
  r->status_reader_.emplace(std::move(sr).value());
  r->profile_reader_.emplace(std::move(pr).value());
  r->writers_[0].emplace(std::move(w0).value());
  r->writers_[1].emplace(std::move(w1).value());
  r->on_duty_since_ = Clock::now();
  return r;
}

void Requester::on_status(const tp::ManeuverStatus& s) {
  const auto now = Clock::now();
  const double unix_s = unix_now_s();
  std::lock_guard lock(m_);
  const auto it = index_.find(key_of(s.spacecraft_id, s.request_id));
  if (it == index_.end()) return;  // someone else's request (statuses are transient-local)
  if (!tp::is_final(s.code)) {
    ++counters_.accepted_samples;
    for (Handle h : it->second) {
      if (!tracked_[h].accepted_at) tracked_[h].accepted_at = now;
    }
    return;
  }
  ++counters_.status_samples;
  bool ended_on[2] = {false, false};
  for (Handle h : it->second) {
    Tracked& t = tracked_[h];
    const bool change = t.latest && s.code == tp::StatusCode::cancelled && t.latest->code != s.code;
    t.latest = s;
    if (change) continue;  // a command cancelled the answered request: not a second answer
    ++t.statuses;
    if (t.status) continue;
    t.status = s;
    t.status_at = now;
    t.status_unix_s = unix_s;
    if (t.sends == 0) continue;
    // Unanswered no more; its instance is ended once per writer that sent it (handles can share a key).
    if (auto u = unanswered_on_[t.writer].find(t.request.spacecraft_id); u != unanswered_on_[t.writer].end()) {
      if (--u->second == 0) unanswered_on_[t.writer].erase(u);
    }
    if (!ended_on[t.writer]) to_end_[t.writer].push_back(h);
    ended_on[t.writer] = true;
  }
}

void Requester::on_profile(const tp::ReferenceProfile& p) {
  std::lock_guard lock(m_);
  const auto it = index_.find(key_of(p.spacecraft_id, p.request_id));
  if (it == index_.end()) return;
  ++counters_.profile_samples;
  auto& newest = newest_profile_order_[p.spacecraft_id];
  for (Handle h : it->second) {
    Tracked& t = tracked_[h];
    t.profile = p;
    ++t.profiles;
    newest = std::max(newest, t.order + 1);
  }
}

Requester::Handle Requester::add(tp::ManeuverRequest request) {
  std::lock_guard lock(m_);
  const Handle h = tracked_.size();
  Tracked t;
  t.order = order_[request.spacecraft_id]++;
  index_[key_of(request.spacecraft_id, request.request_id)].push_back(h);
  t.request = std::move(request);
  tracked_.push_back(std::move(t));
  return h;
}

bool Requester::wait_for_planner(Clock::duration timeout) const {
  // Both directions: the request writer matched by a planner's reader, and this process' status and profile
  // readers matched to a planner's writers. A request written before the answer's path exists is answered all the
  // same (the status is transient-local), but its answer then waits for discovery and the writer's heartbeat.
  const auto end = Clock::now() + timeout;
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::max(Clock::duration::zero(), end - Clock::now()));
  };
  return writers_[0]->wait_for_matched(1, left()) && writers_[1]->wait_for_matched(1, left()) &&
         status_reader_->wait_for_matched(1, left()) && profile_reader_->wait_for_matched(1, left());
}

void Requester::send(Handle h) {
  {
    std::lock_guard lock(m_);
    Tracked& t = tracked_[h];
    const auto now = Clock::now();
    if (t.sends == 0) {
      t.first_sent = now;
      // The writer on duty, unless this spacecraft still waits for an answer on the other: one writer's samples
      // arrive in order, two writers' need not.
      const std::uint8_t other = on_duty_ ^ 1U;
      t.writer = unanswered_on_[other].contains(t.request.spacecraft_id) ? other : on_duty_;
      if (!t.status) {
        unanswered_.push_back(h);
        ++unanswered_on_[t.writer][t.request.spacecraft_id];
      }
    } else {
      ++counters_.resends;
    }
    t.last_sent = now;
    ++t.sends;
  }
  write(h);
}

// The request and its writer are read out of the lock's reach: only add() and send() write them, from this thread.
void Requester::write(Handle h) {
  const tp::ManeuverRequest& r = tracked_[h].request;
  if (tp::Status s = writers_[tracked_[h].writer]->write(r); !s) {
    {
      std::lock_guard lock(m_);
      ++counters_.write_errors;
    }
    if (options_.on_write_error) options_.on_write_error(r, s.error());
  }
}

Outcome Requester::probe(Handle h, Clock::duration max_period, Clock::time_point deadline, Interrupts* interrupts) {
  send(h);
  Clock::duration period = std::chrono::milliseconds(20);
  auto next = Clock::now() + period;
  for (;;) {
    {
      std::lock_guard lock(m_);
      if (counters_.status_samples + counters_.accepted_samples > 0) return Outcome::done;
    }
    const auto now = Clock::now();
    if (now >= deadline) return Outcome::deadline;
    if (now >= next) {
      send(h);
      period = std::min(2 * period, max_period);
      next = now + period;
    }
    if (pause(interrupts, std::chrono::milliseconds(2))) return Outcome::interrupted;
  }
}

// The handles at the front of to_end_ are read outside the lock: only this thread pops them, and a callback only
// appends (a deque's elements stay where they are when it grows at the back). The requests themselves are written
// only by add(), on this thread.
std::size_t Requester::end_answered(Clock::duration wait) {
  const auto end = Clock::now() + wait;
  std::size_t ended = 0;
  for (;;) {
    bool more = false;     // a full batch was ended: there may be more, none pending
    bool pending = false;  // some answered instance waits for its acknowledgement
    for (std::uint8_t w = 0; w < 2; ++w) {
      std::vector<Handle> batch;
      {
        std::lock_guard lock(m_);
        const std::size_t n = std::min(to_end_[w].size(), kEndBatch);
        batch.assign(to_end_[w].begin(), to_end_[w].begin() + static_cast<std::ptrdiff_t>(n));
      }
      // First the acknowledged prefix, then its unregistrations: an unregistration is itself a sample, which a
      // writer that can only tell for all its samples at once (Fast DDS, volatile) would report pending. Fast DDS:
      // never unregister an unacknowledged instance (check_acked_status walk). Cyclone cannot tell: the status has
      // arrived, so a planner has the request, and the unregistration follows the sample in order.
      std::size_t done = 0;
      while (done < batch.size() &&
             writers_[w]->acknowledgement(tracked_[batch[done]].request) != tp::Acknowledgement::pending) {
        ++done;
      }
      std::uint64_t errors = 0;
      for (std::size_t i = 0; i < done; ++i) {
        if (tp::Status st = writers_[w]->unregister_instance(tracked_[batch[i]].request); !st) ++errors;
      }
      std::lock_guard lock(m_);
      to_end_[w].erase(to_end_[w].begin(), to_end_[w].begin() + static_cast<std::ptrdiff_t>(done));
      counters_.ended += done - errors;
      counters_.end_errors += errors;
      ended += done;
      more = more || (done == kEndBatch && !to_end_[w].empty());
      pending = pending || done < batch.size();
    }
    {
      std::lock_guard lock(m_);
      const auto now = Clock::now();
      if (now - on_duty_since_ >= kRotatePeriod) {
        on_duty_ ^= 1U;
        on_duty_since_ = now;
      }
      if ((to_end_[0].empty() && to_end_[1].empty()) || now >= end) return ended;
    }
    if (!more || pending) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::size_t Requester::answered_not_ended() const {
  std::lock_guard lock(m_);
  return to_end_[0].size() + to_end_[1].size();
}

std::size_t Requester::resend_due(const ResendPolicy& policy, Clock::time_point now) {
  end_answered();
  std::vector<Handle> due;
  {
    std::lock_guard lock(m_);
    if (!last_status_progress_ || counters_.status_samples != seen_status_samples_) {
      seen_status_samples_ = counters_.status_samples;
      last_status_progress_ = now;
    }
    const bool quiet = now - *last_status_progress_ >= policy.period;
    std::erase_if(unanswered_, [&](Handle h) { return tracked_[h].status.has_value(); });
    for (Handle h : unanswered_) {
      const auto waited = now - tracked_[h].last_sent;
      const bool is_due = policy.only_when_quiet ? (quiet && waited >= policy.period) || waited >= 10 * policy.period
                                                 : waited >= policy.period;
      if (is_due) due.push_back(h);
    }
  }
  for (Handle h : due) send(h);
  return due.size();
}

std::size_t Requester::outstanding() {
  std::lock_guard lock(m_);
  std::erase_if(unanswered_, [&](Handle h) { return tracked_[h].status.has_value(); });
  return unanswered_.size();
}

Outcome Requester::collect(const ResendPolicy& policy, Clock::time_point deadline, Interrupts* interrupts,
                           const std::function<bool(const View&)>& done) {
  for (;;) {
    if (inspect(done)) return Outcome::done;
    const auto now = Clock::now();
    resend_due(policy, now);
    if (now >= deadline) return Outcome::deadline;
    if (pause(interrupts, std::chrono::milliseconds(20))) return Outcome::interrupted;
  }
}

tp::Status Requester::send_command(const tp::ManeuverCommand& command, Clock::duration match_timeout) {
  if (!command_writer_) {
    auto w = participant_->create_writer<tp::ManeuverCommand>();
    if (!w) return w.error();
    command_writer_.emplace(std::move(w).value());
  }
  // Planner, sim and monitor each match in their own time: wait for the first, then until no new one came for
  // 300 ms. Samples written before a reader has matched the writer back are lost to it (volatile), so the command
  // is written again over 1.5 s; a receiver acts on a command_id once.
  const auto end = Clock::now() + match_timeout;
  (void)command_writer_->wait_for_matched(1, std::chrono::duration_cast<std::chrono::milliseconds>(match_timeout));
  auto matched = command_writer_->matched_count();
  auto stable_since = Clock::now();
  while (Clock::now() < end && Clock::now() - stable_since < std::chrono::milliseconds(300)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (const auto n = command_writer_->matched_count(); n != matched) {
      matched = n;
      stable_since = Clock::now();
    }
  }
  for (const int pause_ms : {0, 100, 200, 400, 800}) {
    std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
    if (tp::Status st = command_writer_->write(command); !st) return st;
  }
  return {};
}

Counters Requester::counters() const {
  std::lock_guard lock(m_);
  return counters_;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  return v[std::min(i, v.size() - 1)];
}

}  // namespace poinsot::client
