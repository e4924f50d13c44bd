// SecurityOptions checks that need no DDS traffic: a partial or broken credential set is refused before any
// vendor code runs, so a participant never comes up half-secured (i.e. silently plain).
#include <gtest/gtest.h>

#include "poinsot/transport/transport.hpp"

namespace tp = poinsot::transport;

namespace {

const std::string kPki = POINSOT_TEST_PKI;

TEST(SecurityOptions, FromDirNamesTheMakeTestPkiLayout) {
  const tp::SecurityOptions s = tp::security_from_dir("/x", "planner");
  EXPECT_EQ(s.identity_ca, "/x/identity_ca.pem");
  EXPECT_EQ(s.permissions_ca, "/x/permissions_ca.pem");
  EXPECT_EQ(s.governance, "/x/governance.p7s");
  EXPECT_EQ(s.identity_cert, "/x/planner.cert.pem");
  EXPECT_EQ(s.private_key, "/x/planner.key.pem");
  EXPECT_EQ(s.permissions, "/x/planner.permissions.p7s");
  EXPECT_TRUE(s.enabled());
  EXPECT_FALSE(tp::SecurityOptions{}.enabled());
}

TEST(SecurityOptions, PartialSetIsRefused) {
  for (tp::Backend b : {tp::Backend::fastdds, tp::Backend::cyclonedds}) {
    tp::ParticipantOptions po;
    po.domain_id = 209;
    po.security = tp::security_from_dir(kPki, "planner");
    po.security.governance.clear();
    auto p = tp::make_participant(b, po);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().code(), tp::ErrorCode::invalid_argument) << p.error().message();
  }
}

TEST(SecurityOptions, MissingFileIsRefused) {
  for (tp::Backend b : {tp::Backend::fastdds, tp::Backend::cyclonedds}) {
    tp::ParticipantOptions po;
    po.domain_id = 209;
    po.security = tp::security_from_dir(kPki, "nobody");
    auto p = tp::make_participant(b, po);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().code(), tp::ErrorCode::config_error) << p.error().message();
  }
}

TEST(SecurityOptions, InprocHasNoSecurity) {
  tp::ParticipantOptions po;
  po.security = tp::security_from_dir(kPki, "planner");
  auto p = tp::make_participant(tp::Backend::inproc, po);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code(), tp::ErrorCode::invalid_argument);
}

}  // namespace
