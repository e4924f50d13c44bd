// Domain <-> generated type mappings of both DDS backends, in both directions, and the IDL bounds as the
// generators saw them. Expected values: the messages themselves (a mapping must be the identity on valid data).
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstring>

#include "cyclonedds/mapping.hpp"
#include "fastdds/mapping.hpp"
#include "fastdds_types/poinsotPubSubTypes.h"
#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/profile_codec.hpp"
#include "support/samples.hpp"

namespace pt = poinsot::transport;
using pt::testing::make_sample;

namespace {

// Cyclone's C mapping makes each bounded string a char[bound + 1]: the bounds the IDL gave idlc must be ours.
static_assert(sizeof(poinsot_ManeuverRequest::spacecraft_id) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_ManeuverRequest::request_id) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_ManeuverRequest::requester) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_ManeuverRequest::method) == pt::kMaxMethodLength + 1);
static_assert(sizeof(poinsot_ManeuverStatus::error_code) == pt::kMaxErrorCodeLength + 1);
static_assert(sizeof(poinsot_ManeuverStatus::error_message) == pt::kMaxErrorMessageLength + 1);
static_assert(sizeof(poinsot_ReferenceProfile::method) == pt::kMaxMethodLength + 1);
static_assert(sizeof(poinsot_ReferenceProfile::law_parameters) == pt::kMaxLawParameters * sizeof(double));
static_assert(sizeof(poinsot_ReferenceProfile::binding_limit) == pt::kMaxLimitNameLength + 1);
static_assert(sizeof(poinsot_ReferenceProfile::inertia_kg_m2) == 9 * sizeof(double));
static_assert(sizeof(poinsot_ManeuverRequest::inertia_kg_m2) == 9 * sizeof(double));
static_assert(sizeof(poinsot_AttitudeTelemetry::torque_cmd_Nm) == 3 * sizeof(double));
static_assert(sizeof(poinsot_Heartbeat::component_name) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_Heartbeat::lifecycle_state) == pt::kMaxShortNameLength + 1);
static_assert(sizeof(poinsot_Heartbeat::transport) == pt::kMaxShortNameLength + 1);
static_assert(sizeof(poinsot_EventReport::component_name) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_EventReport::event_name) == pt::kMaxIdLength + 1);
static_assert(sizeof(poinsot_EventReport::text) == pt::kMaxEventTextLength + 1);
// Fast DDS maps them to fixed_string<bound>.
static_assert(std::is_same_v<std::decay_t<decltype(std::declval<::poinsot::ManeuverRequest>().spacecraft_id())>,
                             eprosima::fastrtps::fixed_string<pt::kMaxIdLength>>);
static_assert(std::is_same_v<std::decay_t<decltype(std::declval<::poinsot::ManeuverStatus>().error_message())>,
                             eprosima::fastrtps::fixed_string<pt::kMaxErrorMessageLength>>);
static_assert(std::is_same_v<std::decay_t<decltype(std::declval<::poinsot::Heartbeat>().transport())>,
                             eprosima::fastrtps::fixed_string<pt::kMaxShortNameLength>>);
static_assert(std::is_same_v<std::decay_t<decltype(std::declval<::poinsot::EventReport>().text())>,
                             eprosima::fastrtps::fixed_string<pt::kMaxEventTextLength>>);

template <class T>
struct Types;
template <>
struct Types<pt::ManeuverRequest> {
  using Fast = ::poinsot::ManeuverRequest;
  using FastPubSub = ::poinsot::ManeuverRequestPubSubType;
  using Cyc = poinsot_ManeuverRequest;
};
template <>
struct Types<pt::ManeuverStatus> {
  using Fast = ::poinsot::ManeuverStatus;
  using FastPubSub = ::poinsot::ManeuverStatusPubSubType;
  using Cyc = poinsot_ManeuverStatus;
};
template <>
struct Types<pt::ReferenceProfile> {
  using Fast = ::poinsot::ReferenceProfile;
  using FastPubSub = ::poinsot::ReferenceProfilePubSubType;
  using Cyc = poinsot_ReferenceProfile;
};
template <>
struct Types<pt::AttitudeTelemetry> {
  using Fast = ::poinsot::AttitudeTelemetry;
  using FastPubSub = ::poinsot::AttitudeTelemetryPubSubType;
  using Cyc = poinsot_AttitudeTelemetry;
};
template <>
struct Types<pt::Heartbeat> {
  using Fast = ::poinsot::Heartbeat;
  using FastPubSub = ::poinsot::HeartbeatPubSubType;
  using Cyc = poinsot_Heartbeat;
};
template <>
struct Types<pt::EventReport> {
  using Fast = ::poinsot::EventReport;
  using FastPubSub = ::poinsot::EventReportPubSubType;
  using Cyc = poinsot_EventReport;
};

template <>
struct Types<pt::ManeuverCommand> {
  using Fast = ::poinsot::ManeuverCommand;
  using FastPubSub = ::poinsot::ManeuverCommandPubSubType;
  using Cyc = poinsot_ManeuverCommand;
};
template <>
struct Types<pt::ClockTick> {
  using Fast = ::poinsot::ClockTick;
  using FastPubSub = ::poinsot::ClockTickPubSubType;
  using Cyc = poinsot_ClockTick;
};

template <class T>
class Mapping : public ::testing::Test {};
using MessageTypes =
    ::testing::Types<pt::ManeuverRequest, pt::ManeuverStatus, pt::ReferenceProfile, pt::AttitudeTelemetry,
                     pt::Heartbeat, pt::ManeuverCommand, pt::ClockTick, pt::EventReport>;
TYPED_TEST_SUITE(Mapping, MessageTypes);

template <class T>
void cyc_to_wire(const T& in, typename Types<T>::Cyc& out, std::vector<poinsot_ProfileSample>& storage) {
  if constexpr (std::is_same_v<T, pt::ReferenceProfile>) {
    pt::cyclonedds::to_wire(in, out, storage);
  } else {
    (void)storage;
    pt::cyclonedds::to_wire(in, out);
  }
}

}  // namespace

TYPED_TEST(Mapping, FastDomainToWireToDomainIsIdentity) {
  for (int i = 0; i < 4; ++i) {
    const TypeParam original = make_sample<TypeParam>(i);
    ASSERT_TRUE(pt::validate(original).ok());
    typename Types<TypeParam>::Fast wire;
    pt::fastdds::to_wire(original, wire);
    TypeParam back;
    ASSERT_TRUE(pt::fastdds::from_wire(wire, back).ok());
    EXPECT_EQ(back, original) << "index " << i;
  }
}

TYPED_TEST(Mapping, FastSurvivesCdrSerialization) {
  using PubSub = typename Types<TypeParam>::FastPubSub;
  const TypeParam original = make_sample<TypeParam>(0);
  typename Types<TypeParam>::Fast wire;
  pt::fastdds::to_wire(original, wire);
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&wire)());
  ASSERT_TRUE(type.serialize(&wire, &payload));
  typename Types<TypeParam>::Fast decoded;
  ASSERT_TRUE(type.deserialize(&payload, &decoded));
  EXPECT_TRUE(decoded == wire);
  TypeParam back;
  ASSERT_TRUE(pt::fastdds::from_wire(decoded, back).ok());
  EXPECT_EQ(back, original);
}

TYPED_TEST(Mapping, FastWireToDomainToWireIsIdentity) {
  typename Types<TypeParam>::Fast wire;
  pt::fastdds::to_wire(make_sample<TypeParam>(1), wire);
  TypeParam domain;
  ASSERT_TRUE(pt::fastdds::from_wire(wire, domain).ok());
  typename Types<TypeParam>::Fast again;
  pt::fastdds::to_wire(domain, again);
  EXPECT_TRUE(again == wire);
}

TYPED_TEST(Mapping, CycloneDomainToWireToDomainIsIdentity) {
  for (int i = 0; i < 4; ++i) {
    const TypeParam original = make_sample<TypeParam>(i);
    typename Types<TypeParam>::Cyc wire{};
    std::vector<poinsot_ProfileSample> storage;
    cyc_to_wire(original, wire, storage);
    TypeParam back;
    ASSERT_TRUE(pt::cyclonedds::from_wire(wire, back).ok());
    EXPECT_EQ(back, original) << "index " << i;
  }
}

TYPED_TEST(Mapping, CycloneWireToDomainToWireIsIdentity) {
  typename Types<TypeParam>::Cyc wire{};
  std::vector<poinsot_ProfileSample> storage;
  cyc_to_wire(make_sample<TypeParam>(2), wire, storage);
  TypeParam domain;
  ASSERT_TRUE(pt::cyclonedds::from_wire(wire, domain).ok());
  typename Types<TypeParam>::Cyc again{};
  std::vector<poinsot_ProfileSample> storage2;
  cyc_to_wire(domain, again, storage2);
  if constexpr (std::is_same_v<TypeParam, pt::ReferenceProfile>) {
    ASSERT_EQ(again.samples._length, wire.samples._length);
    EXPECT_EQ(0, std::memcmp(again.samples._buffer, wire.samples._buffer,
                             wire.samples._length * sizeof(poinsot_ProfileSample)));
    again.samples = wire.samples;  // compare the rest bytewise
  }
  // Bytewise on purpose: both are value-initialised (padding zeroed) and the mappings write members only, so any
  // member that did not round-trip shows up, whatever its type.
  EXPECT_EQ(0, std::memcmp(&again, &wire, sizeof wire));  // NOLINT(bugprone-suspicious-memory-comparison)
}

TEST(MappingChecks, UnknownStatusCodeFromTheWireIsRejected) {
  ::poinsot::ManeuverStatus fast;
  pt::fastdds::to_wire(make_sample<pt::ManeuverStatus>(0), fast);
  fast.code() = static_cast<::poinsot::StatusCode>(7);
  pt::ManeuverStatus out;
  const pt::Status s1 = pt::fastdds::from_wire(fast, out);
  ASSERT_FALSE(s1.ok());
  EXPECT_EQ(s1.error().code(), pt::ErrorCode::invalid_value);

  poinsot_ManeuverStatus cyc{};
  pt::cyclonedds::to_wire(make_sample<pt::ManeuverStatus>(0), cyc);
  const std::int32_t bad = 256;  // would wrap to "ok" in a careless uint8 cast
  static_assert(sizeof cyc.code == sizeof bad);
  std::memcpy(&cyc.code, &bad, sizeof bad);
  const pt::Status s2 = pt::cyclonedds::from_wire(cyc, out);
  ASSERT_FALSE(s2.ok());
  EXPECT_EQ(s2.error().code(), pt::ErrorCode::invalid_value);
  EXPECT_EQ(s2.error().message(), "unknown StatusCode 256");
}

TEST(MappingChecks, OtherSchemaVersionFromTheWireIsRejected) {
  poinsot_Heartbeat cyc{};
  pt::cyclonedds::to_wire(make_sample<pt::Heartbeat>(0), cyc);
  cyc.schema_version = pt::kSchemaVersion + 1;
  pt::Heartbeat out;
  const pt::Status s = pt::cyclonedds::from_wire(cyc, out);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), pt::ErrorCode::invalid_value);
}

TEST(MappingChecks, SchemaVersionIsTheIdlConstantForBothGenerators) {
  // The IDL states SCHEMA_VERSION once; messages.hpp's kSchemaVersion must be it (also static_asserted in the
  // mappings), and every message built here carries it.
  EXPECT_EQ(::poinsot::SCHEMA_VERSION, pt::kSchemaVersion);
  EXPECT_EQ(poinsot_SCHEMA_VERSION, pt::kSchemaVersion);
  EXPECT_EQ(pt::kSchemaVersion, 3);
  EXPECT_EQ(pt::EventReport{}.schema_version, pt::kSchemaVersion);
  EXPECT_EQ(pt::Heartbeat{}.schema_version, pt::kSchemaVersion);
}

TEST(MappingChecks, UnknownEventSeverityFromTheWireIsRejected) {
  poinsot_EventReport cyc{};
  pt::cyclonedds::to_wire(make_sample<pt::EventReport>(0), cyc);
  const std::int32_t bad = 3;
  static_assert(sizeof cyc.severity == sizeof bad);
  std::memcpy(&cyc.severity, &bad, sizeof bad);
  pt::EventReport out;
  const pt::Status s = pt::cyclonedds::from_wire(cyc, out);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), pt::ErrorCode::invalid_value);
  EXPECT_EQ(s.error().message(), "unknown EventSeverity 3");
  EXPECT_EQ(static_cast<int>(::poinsot::SEVERITY_ERROR), static_cast<int>(poinsot_SEVERITY_ERROR));
}

TEST(MappingChecks, UnknownCommandKindFromTheWireIsRejectedAndKnownOnesDecode) {
  poinsot_ManeuverCommand cyc{};
  pt::cyclonedds::to_wire(make_sample<pt::ManeuverCommand>(0), cyc);
  pt::ManeuverCommand out;
  for (const pt::CommandKind kind : {pt::CommandKind::cancel, pt::CommandKind::abort}) {
    pt::ManeuverCommand c = make_sample<pt::ManeuverCommand>(0);
    c.kind = kind;
    pt::cyclonedds::to_wire(c, cyc);
    ASSERT_TRUE(pt::cyclonedds::from_wire(cyc, out).ok());
    EXPECT_EQ(out.kind, kind);
  }
  const std::int32_t bad = -1;  // every bit set: no C enum value, and no careless cast may make it one
  static_assert(sizeof cyc.kind == sizeof bad);
  std::memcpy(&cyc.kind, &bad, sizeof bad);
  const pt::Status s = pt::cyclonedds::from_wire(cyc, out);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), pt::ErrorCode::invalid_value);
  EXPECT_EQ(s.error().message(), "unknown CommandKind 4294967295");
}

TEST(MappingChecks, StatusCodeEnumValuesAgreeAcrossGenerators) {
  // The wire carries the enum as a 32-bit ordinal; both generators must number it as the IDL lists it.
  EXPECT_EQ(static_cast<int>(::poinsot::STATUS_OK), static_cast<int>(poinsot_STATUS_OK));
  EXPECT_EQ(static_cast<int>(::poinsot::STATUS_REJECTED), static_cast<int>(poinsot_STATUS_REJECTED));
  EXPECT_EQ(static_cast<int>(::poinsot::STATUS_FAILED), static_cast<int>(poinsot_STATUS_FAILED));
  EXPECT_EQ(sizeof(poinsot_StatusCode), 4U);
}

// optimal_torque's law (19 numbers; law_parameters holds 16) through each vendor's mapping, Fast DDS also through
// CDR: the decoded law evaluates like the solver's, and nothing was dropped on the way (issue 11).
TEST(MappingChecks, TorqueLawCrossesBothVendorsWhole) {
  namespace ps = poinsot::solver;
  ps::ManeuverSpec spec;
  spec.qT = ps::Quat(std::cos(0.6), std::sin(0.6) * 0.48, std::sin(0.6) * 0.6, std::sin(0.6) * 0.64);
  spec.w0_rad_s = {0.002, -0.001, 0.0};
  spec.T_s = 50.0;
  ps::Mat3 I;
  I << 150, 3, -2, 3, 240, 5, -2, 5, 310;
  spec.vehicle = ps::Vehicle{I};
  spec.actuator_limits.torque_Nm = {1.0, 1.0, 1.0};
  const auto solved = ps::solve(spec, ps::SolveOptions{.method = ps::Method::optimal_torque});
  ASSERT_TRUE(solved.ok()) << solved.error().message();
  const auto msg = pt::make_reference_profile(solved.value(), "sc-1", "torque", 7.0, 0.0,
                                              pt::PlanContext{spec.vehicle, spec.actuator_limits, false, {}});
  ASSERT_TRUE(msg.ok());
  ASSERT_EQ(msg->law_kind, pt::kLawTorque);

  ::poinsot::ReferenceProfile fast;
  pt::fastdds::to_wire(*msg, fast);
  ::poinsot::ReferenceProfilePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&fast)());
  ASSERT_TRUE(type.serialize(&fast, &payload));
  ::poinsot::ReferenceProfile fast_decoded;
  ASSERT_TRUE(type.deserialize(&payload, &fast_decoded));
  pt::ReferenceProfile via_fast;
  ASSERT_TRUE(pt::fastdds::from_wire(fast_decoded, via_fast).ok());

  poinsot_ReferenceProfile cyc{};
  std::vector<poinsot_ProfileSample> storage;
  pt::cyclonedds::to_wire(*msg, cyc, storage);
  pt::ReferenceProfile via_cyclone;
  ASSERT_TRUE(pt::cyclonedds::from_wire(cyc, via_cyclone).ok());

  for (const pt::ReferenceProfile* m : {&via_fast, &via_cyclone}) {
    EXPECT_EQ(*m, *msg);
    const auto p = pt::to_solver_profile(*m);
    ASSERT_TRUE(p.ok()) << p.error().message();
    for (double t : {0.0, 12.5, 25.0, 49.0, 50.0}) {
      const ps::KinematicState a = solved->at(t), b = p->at(t);
      EXPECT_LT(ps::attitude_error_angle_rad(a.q, b.q), 1e-15) << t;
      EXPECT_LT((a.eps - b.eps).norm(), 1e-18) << t;
    }
    EXPECT_NEAR(ps::torque_summary(p.value(), *spec.vehicle).J_torque, m->J_torque_N2m2s, 1e-12 * m->J_torque_N2m2s);
  }
}
