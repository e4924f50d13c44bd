// In-process backend, for unit tests only: one process-wide bus per (domain, topic). Delivery is synchronous, on the
// writer's thread inside write(). It implements reliability/durability matching, transient-local keep-last per
// instance, and the incompatible-QoS events, but no deadline or liveliness timers.
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "../src/backend.hpp"

namespace poinsot::transport::detail {
namespace {

// What the bus needs to know about a message type it only sees as void*: its instance key (from the topic traits)
// and a copy for the transient-local history.
struct TypeOps {
  std::string (*key)(const void*);
  std::shared_ptr<const void> (*clone)(const void*);
};

TypeOps ops_for(TopicId id) {
  return visit_topic(
      id,
      []<class T>(std::type_identity<T>) {
        return TypeOps{[](const void* p) { return instance_key(*static_cast<const T*>(p)); },
                       [](const void* p) -> std::shared_ptr<const void> {
                         return std::make_shared<const T>(*static_cast<const T*>(p));
                       }};
      },
      TypeOps{nullptr, nullptr});
}

struct ReaderState {
  TopicId topic = TopicId::heartbeat;  // always set by create_reader
  QosSpec qos;
  ErasedCallback callback;
  std::shared_ptr<EventSink> sink;
  std::mutex mutex;  // held while the callback runs, so destruction waits for it
  bool alive = true;

  void deliver(const void* msg) {
    std::lock_guard lock(mutex);
    if (alive) invoke_user_callback(callback, msg, *sink, topic);
  }
};

struct WriterState {
  QosSpec qos;
  std::shared_ptr<EventSink> sink;
  std::map<std::string, std::deque<std::shared_ptr<const void>>> history;  // transient-local only
};

struct TopicBus {
  std::mutex mutex;
  std::vector<std::shared_ptr<ReaderState>> readers;
  std::vector<std::shared_ptr<WriterState>> writers;
};

class Bus {
 public:
  static std::shared_ptr<TopicBus> topic(int domain, std::string_view name) {
    static std::mutex m;
    static std::map<std::pair<int, std::string>, std::shared_ptr<TopicBus>> buses;
    std::lock_guard lock(m);
    auto& b = buses[{domain, std::string(name)}];
    if (!b) b = std::make_shared<TopicBus>();
    return b;
  }
};

void report_incompatible(const WriterState& w, const ReaderState& r, TopicId topic, const std::string& policy) {
  w.sink->emit({EventKind::offered_incompatible_qos, topic, 0, 1, policy});
  r.sink->emit({EventKind::requested_incompatible_qos, topic, 0, 1, policy});
}

class InprocWriter final : public WriterImpl {
 public:
  InprocWriter(const TopicSpec& spec, std::shared_ptr<TopicBus> bus, std::shared_ptr<WriterState> state)
      : ops_(ops_for(spec.id)), bus_(std::move(bus)), state_(std::move(state)) {}
  ~InprocWriter() override {
    std::lock_guard lock(bus_->mutex);
    std::erase(bus_->writers, state_);
  }
  Status write(const void* msg) override {
    std::vector<std::shared_ptr<ReaderState>> targets;
    {
      std::lock_guard lock(bus_->mutex);
      if (state_->qos.durability == Durability::transient_local) {
        auto& h = state_->history[ops_.key(msg)];
        h.push_back(ops_.clone(msg));
        while (static_cast<std::int32_t>(h.size()) > state_->qos.history_depth) h.pop_front();
      }
      for (const auto& r : bus_->readers) {
        if (incompatible_policy(state_->qos, r->qos).empty()) targets.push_back(r);
      }
    }
    for (const auto& r : targets) r->deliver(msg);
    return {};
  }
  Status unregister_instance(const void* msg) override {
    std::lock_guard lock(bus_->mutex);
    state_->history.erase(ops_.key(msg));
    return {};
  }
  Acknowledgement acknowledgement(const void* /*msg*/) override {
    return Acknowledgement::acknowledged;  // delivery is synchronous
  }
  int matched_count() const override {
    std::lock_guard lock(bus_->mutex);
    int n = 0;
    for (const auto& r : bus_->readers) n += incompatible_policy(state_->qos, r->qos).empty() ? 1 : 0;
    return n;
  }

 private:
  TypeOps ops_;
  std::shared_ptr<TopicBus> bus_;
  std::shared_ptr<WriterState> state_;
};

class InprocReader final : public ReaderImpl {
 public:
  InprocReader(std::shared_ptr<TopicBus> bus, std::shared_ptr<ReaderState> state)
      : bus_(std::move(bus)), state_(std::move(state)) {}
  ~InprocReader() override {
    {
      std::lock_guard lock(bus_->mutex);
      std::erase(bus_->readers, state_);
    }
    std::lock_guard lock(state_->mutex);
    state_->alive = false;
  }
  int matched_count() const override {
    std::lock_guard lock(bus_->mutex);
    int n = 0;
    for (const auto& w : bus_->writers) n += incompatible_policy(w->qos, state_->qos).empty() ? 1 : 0;
    return n;
  }
  bool holds_instance(const void* /*msg*/) const override { return false; }  // delivers synchronously, keeps none

 private:
  std::shared_ptr<TopicBus> bus_;
  std::shared_ptr<ReaderState> state_;
};

class InprocParticipant final : public ParticipantImpl {
 public:
  InprocParticipant(int domain, std::shared_ptr<EventSink> sink) : domain_(domain), sink_(std::move(sink)) {}

  Result<std::unique_ptr<WriterImpl>> create_writer(const TopicSpec& topic, const EndpointOptions& options) override {
    auto bus = Bus::topic(domain_, topic.topic_name);
    auto state = std::make_shared<WriterState>();
    state->qos = options.qos.value_or(topic.qos);
    state->sink = sink_;
    std::lock_guard lock(bus->mutex);
    for (const auto& r : bus->readers) {
      if (auto p = incompatible_policy(state->qos, r->qos); !p.empty()) report_incompatible(*state, *r, topic.id, p);
    }
    bus->writers.push_back(state);
    return std::unique_ptr<WriterImpl>(std::make_unique<InprocWriter>(topic, bus, state));
  }

  Result<std::unique_ptr<ReaderImpl>> create_reader(const TopicSpec& topic, const EndpointOptions& options,
                                                    ErasedCallback on_data) override {
    auto bus = Bus::topic(domain_, topic.topic_name);
    auto state = std::make_shared<ReaderState>();
    state->topic = topic.id;
    state->qos = options.qos.value_or(topic.qos);
    state->callback = std::move(on_data);
    state->sink = sink_;
    std::vector<std::shared_ptr<const void>> backlog;
    {
      std::lock_guard lock(bus->mutex);
      for (const auto& w : bus->writers) {
        if (auto p = incompatible_policy(w->qos, state->qos); !p.empty()) {
          report_incompatible(*w, *state, topic.id, p);
          continue;
        }
        if (state->qos.durability != Durability::transient_local) continue;
        for (const auto& [key, samples] : w->history) backlog.insert(backlog.end(), samples.begin(), samples.end());
      }
      bus->readers.push_back(state);
    }
    for (const auto& s : backlog) state->deliver(s.get());
    return std::unique_ptr<ReaderImpl>(std::make_unique<InprocReader>(bus, state));
  }

 private:
  int domain_;
  std::shared_ptr<EventSink> sink_;
};

}  // namespace

ImplResult make_inproc_participant(const ParticipantOptions& options, std::shared_ptr<EventSink> sink) {
  return std::unique_ptr<ParticipantImpl>(std::make_unique<InprocParticipant>(options.domain_id, std::move(sink)));
}

}  // namespace poinsot::transport::detail
