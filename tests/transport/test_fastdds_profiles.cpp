// config/fastdds_profiles.xml must carry the topic table's QoS: the Fast DDS backend prefers the XML profile, the
// Cyclone backend applies the table, so any difference would make the two vendors behave differently.
// Creates one Fast DDS participant (loopback-only project configuration) on its own domain.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "fastdds_qos.hpp"
#include "poinsot/transport/topics.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace pt = poinsot::transport;

TEST(FastDdsProfiles, EveryTopicProfileMatchesTheTable) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(POINSOT_FASTDDS_PROFILES),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipant* p = factory->create_participant_with_profile(99, "poinsot_participant");
  ASSERT_NE(p, nullptr);
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  for (const pt::TopicSpec& t : pt::all_topics()) {
    SCOPED_TRACE(std::string(t.topic_name));
    fdds::DataWriterQos wq;
    ASSERT_EQ(pub->get_datawriter_qos_from_profile(std::string(t.profile_name) + ".writer", wq),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(pt::fastdds::spec_from(wq), t.qos);
    EXPECT_LE(wq.resource_limits().max_instances, 0) << "Fast DDS's default of 10 instances would cap requests";
    EXPECT_EQ(wq.data_sharing().kind(), fdds::OFF);
    fdds::DataReaderQos rq;
    ASSERT_EQ(sub->get_datareader_qos_from_profile(std::string(t.profile_name) + ".reader", rq),
              eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
    pt::QosSpec expected = t.qos;
    expected.heartbeat_period = pt::QosSpec{}.heartbeat_period;  // readers have none; spec_from leaves the default
    EXPECT_EQ(pt::fastdds::spec_from(rq), expected);
    EXPECT_LE(rq.resource_limits().max_instances, 0);
  }
  p->delete_contained_entities();
  EXPECT_EQ(factory->delete_participant(p), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
}
