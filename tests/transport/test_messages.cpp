// Bounds are enforced before any write: an over-long field is an error, never a truncation.
#include <gtest/gtest.h>

#include "poinsot/transport/messages.hpp"
#include "support/samples.hpp"

namespace pt = poinsot::transport;
using pt::testing::make_sample;

TEST(Validate, SamplesAtTheirFullBoundsAreValid) {
  EXPECT_TRUE(pt::validate(make_sample<pt::ManeuverRequest>(0)).ok());
  EXPECT_TRUE(pt::validate(make_sample<pt::ManeuverStatus>(0)).ok());
  const auto profile = make_sample<pt::ReferenceProfile>(0);
  EXPECT_EQ(profile.samples.size(), pt::kMaxProfileSamples);
  EXPECT_TRUE(pt::validate(profile).ok());
  EXPECT_TRUE(pt::validate(make_sample<pt::AttitudeTelemetry>(0)).ok());
  EXPECT_TRUE(pt::validate(make_sample<pt::Heartbeat>(0)).ok());
}

TEST(Validate, OneCharacterOverTheBoundIsRejected) {
  auto r = make_sample<pt::ManeuverRequest>(0);
  r.request_id.push_back('x');
  const pt::Status s = pt::validate(r);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), pt::ErrorCode::bound_exceeded);
  EXPECT_NE(s.error().message().find("request_id"), std::string::npos);

  auto st = make_sample<pt::ManeuverStatus>(0);
  st.error_message.push_back('x');
  EXPECT_EQ(pt::validate(st).error().code(), pt::ErrorCode::bound_exceeded);

  auto hb = make_sample<pt::Heartbeat>(0);
  hb.transport = std::string(pt::kMaxShortNameLength + 1, 't');
  EXPECT_EQ(pt::validate(hb).error().code(), pt::ErrorCode::bound_exceeded);
}

TEST(Validate, EmbeddedNulIsRejected) {
  auto t = make_sample<pt::AttitudeTelemetry>(0);
  t.spacecraft_id = std::string("sc\0x", 4);
  EXPECT_EQ(pt::validate(t).error().code(), pt::ErrorCode::bound_exceeded);
}

TEST(Validate, SequenceAndCountBounds) {
  auto p = make_sample<pt::ReferenceProfile>(0);
  p.samples.emplace_back();
  EXPECT_EQ(pt::validate(p).error().code(), pt::ErrorCode::bound_exceeded);
  p = make_sample<pt::ReferenceProfile>(1);
  p.law_parameter_count = pt::kMaxLawParameters + 1;
  EXPECT_EQ(pt::validate(p).error().code(), pt::ErrorCode::invalid_value);
  p = make_sample<pt::ReferenceProfile>(1);
  p.law_kind = 3;  // 0 conical, 1 extremal, 2 torque
  EXPECT_EQ(pt::validate(p).error().code(), pt::ErrorCode::invalid_value);
  p = make_sample<pt::ReferenceProfile>(1);
  p.binding_limit.assign(pt::kMaxLimitNameLength + 1, 'x');
  EXPECT_EQ(pt::validate(p).error().code(), pt::ErrorCode::bound_exceeded);
}

TEST(Validate, SchemaVersionMustMatch) {
  auto h = make_sample<pt::Heartbeat>(0);
  h.schema_version = 0;
  EXPECT_EQ(pt::validate(h).error().code(), pt::ErrorCode::invalid_value);
}
