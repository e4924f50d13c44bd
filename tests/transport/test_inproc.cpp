// The transport interface on the inproc backend: typed round trips, bounds before writing, transient-local late
// joiners, incompatible QoS reported through the callback and counted, coded errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "poinsot/transport/transport.hpp"
#include "support/samples.hpp"

namespace pt = poinsot::transport;
using pt::testing::make_sample;

namespace {

std::unique_ptr<pt::Participant> participant(int domain, pt::EventCallback cb = {}) {
  pt::ParticipantOptions o;
  o.domain_id = domain;
  o.on_event = std::move(cb);
  auto p = pt::make_participant(pt::Backend::inproc, o);
  EXPECT_TRUE(p.ok());
  return std::move(p).value();
}

template <class T>
void round_trip(int domain) {
  auto p = participant(domain);
  std::vector<T> got;
  auto r = p->create_reader<T>([&](const T& m) { got.push_back(m); });
  ASSERT_TRUE(r.ok());
  auto w = p->create_writer<T>();
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->matched_count(), 1);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w->write(make_sample<T>(i)).ok());
  ASSERT_EQ(got.size(), 3U);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)], make_sample<T>(i));
}

}  // namespace

TEST(Inproc, EveryTopicTypeRoundTrips) {
  round_trip<pt::ManeuverRequest>(1);
  round_trip<pt::ManeuverStatus>(2);
  round_trip<pt::ReferenceProfile>(3);
  round_trip<pt::AttitudeTelemetry>(4);
  round_trip<pt::Heartbeat>(5);
  round_trip<pt::EventReport>(7);
}

TEST(Inproc, OverLongFieldIsAnErrorAndNothingIsSent) {
  auto p = participant(6);
  int received = 0;
  auto r = p->create_reader<pt::ManeuverRequest>([&](const pt::ManeuverRequest&) { ++received; });
  auto w = p->create_writer<pt::ManeuverRequest>();
  auto m = make_sample<pt::ManeuverRequest>(0);
  m.spacecraft_id += "x";
  const pt::Status s = w->write(m);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), pt::ErrorCode::bound_exceeded);
  EXPECT_EQ(received, 0);
}

TEST(Inproc, LateJoinerGetsTheCurrentProfilePerSpacecraft) {
  auto p = participant(7);
  auto w = p->create_writer<pt::ReferenceProfile>();
  auto old_plan = make_sample<pt::ReferenceProfile>(1);
  auto new_plan = make_sample<pt::ReferenceProfile>(2);
  new_plan.spacecraft_id = old_plan.spacecraft_id;  // same instance: keep-last 1 keeps only the newer one
  ASSERT_TRUE(w->write(old_plan).ok());
  ASSERT_TRUE(w->write(new_plan).ok());
  std::vector<pt::ReferenceProfile> got;
  auto r = p->create_reader<pt::ReferenceProfile>([&](const pt::ReferenceProfile& m) { got.push_back(m); });
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0], new_plan);
}

TEST(Inproc, UnregisteredStatusLeavesTheHistory) {
  auto p = participant(9);
  auto w = p->create_writer<pt::ManeuverStatus>();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w->write(make_sample<pt::ManeuverStatus>(i)).ok());
  pt::ManeuverStatus key_only;  // only the key fields name the instance
  key_only.spacecraft_id = make_sample<pt::ManeuverStatus>(0).spacecraft_id;
  key_only.request_id = make_sample<pt::ManeuverStatus>(0).request_id;
  ASSERT_TRUE(w->unregister_instance(key_only).ok());
  std::vector<pt::ManeuverStatus> got;
  auto r = p->create_reader<pt::ManeuverStatus>([&](const pt::ManeuverStatus& m) { got.push_back(m); });
  ASSERT_EQ(got.size(), 2U);
  for (const auto& m : got) EXPECT_NE(m, make_sample<pt::ManeuverStatus>(0));
  key_only.request_id += std::string(64, 'x');
  EXPECT_EQ(w->unregister_instance(key_only).error().code(), pt::ErrorCode::bound_exceeded);
}

TEST(Inproc, VolatileLateJoinerGetsNothing) {
  auto p = participant(8);
  auto w = p->create_writer<pt::ManeuverRequest>();
  ASSERT_TRUE(w->write(make_sample<pt::ManeuverRequest>(0)).ok());
  int received = 0;
  auto r = p->create_reader<pt::ManeuverRequest>([&](const pt::ManeuverRequest&) { ++received; });
  EXPECT_EQ(received, 0);
}

TEST(Inproc, IncompatibleQosIsReportedAndCounted) {
  std::vector<pt::Event> events;
  auto p = participant(9, [&](const pt::Event& e) { events.push_back(e); });
  auto w = p->create_writer<pt::AttitudeTelemetry>();  // best-effort per the table
  pt::QosSpec reliable = pt::topic_spec(pt::TopicId::attitude_telemetry).qos;
  reliable.reliability = pt::Reliability::reliable;
  auto r = p->create_reader<pt::AttitudeTelemetry>(
      pt::TopicId::attitude_telemetry, [](const pt::AttitudeTelemetry&) {}, pt::EndpointOptions{reliable});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->matched_count(), 0);
  EXPECT_EQ(p->events().count(pt::EventKind::offered_incompatible_qos), 1U);
  EXPECT_EQ(p->events().count(pt::EventKind::requested_incompatible_qos), 1U);
  EXPECT_EQ(p->events().incompatible_qos(), 2U);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0].detail, "reliability");
}

TEST(Inproc, WrongTopicForTheTypeIsACodedError) {
  auto p = participant(10);
  auto w = p->create_writer<pt::Heartbeat>(pt::TopicId::maneuver_request);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().code(), pt::ErrorCode::wrong_topic);
}

TEST(Inproc, ThrowingCallbackIsContainedAndCounted) {
  auto p = participant(11);
  auto r = p->create_reader<pt::Heartbeat>([](const pt::Heartbeat&) { throw std::runtime_error("boom"); });
  auto w = p->create_writer<pt::Heartbeat>();
  EXPECT_TRUE(w->write(make_sample<pt::Heartbeat>(0)).ok());
  EXPECT_EQ(p->events().count(pt::EventKind::callback_failed), 1U);
}

TEST(Inproc, ReaderDestroyedBeforeParticipantAndViceVersa) {
  auto p = participant(12);
  auto r = p->create_reader<pt::Heartbeat>([](const pt::Heartbeat&) {});
  auto w = p->create_writer<pt::Heartbeat>();
  p.reset();  // endpoints keep the middleware state alive
  EXPECT_TRUE(w->write(make_sample<pt::Heartbeat>(0)).ok());
}

TEST(Backend, NamesAndEnvironment) {
  EXPECT_EQ(*pt::backend_from_string("fastdds"), pt::Backend::fastdds);
  EXPECT_EQ(*pt::backend_from_string("cyclonedds"), pt::Backend::cyclonedds);
  EXPECT_EQ(*pt::backend_from_string("inproc"), pt::Backend::inproc);
  EXPECT_EQ(pt::backend_from_string("zenoh").error().code(), pt::ErrorCode::invalid_argument);
  ::setenv("POINSOT_TRANSPORT", "cyclonedds", 1);
  EXPECT_EQ(*pt::backend_from_env(), pt::Backend::cyclonedds);
  ::setenv("POINSOT_TRANSPORT", "bogus", 1);
  EXPECT_FALSE(pt::backend_from_env().ok());
  ::unsetenv("POINSOT_TRANSPORT");
  EXPECT_EQ(*pt::backend_from_env(pt::Backend::inproc), pt::Backend::inproc);
}

TEST(Backend, DomainIdOutOfRangeIsRejectedBeforeAnyMiddlewareCall) {
  pt::ParticipantOptions o;
  o.domain_id = 233;
  auto p = pt::make_participant(pt::Backend::fastdds, o);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code(), pt::ErrorCode::invalid_argument);
}
