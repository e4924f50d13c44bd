// The topic traits against their sources: the IDL's @key fields and struct names, and the in-process backend's
// instance keys (taken from the traits, so a wrong traits entry shows here rather than as a lost sample).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "poinsot/transport/topics.hpp"

namespace pt = poinsot::transport;

namespace {

// struct name -> its @key fields joined by ", ", in declaration order.
std::map<std::string, std::string> idl_keys() {
  std::ifstream in(POINSOT_IDL_FILE);
  std::stringstream text;
  text << in.rdbuf();
  std::map<std::string, std::string> keys;
  std::string current;
  const std::regex struct_re(R"(^\s*struct\s+(\w+))");
  const std::regex key_re(R"(^\s*@key\s+[\w<>:,\s]+?\s(\w+)\s*;)");
  std::string line;
  while (std::getline(text, line)) {
    std::smatch m;
    if (std::regex_search(line, m, struct_re)) {
      current = m[1];
      keys[current];
    } else if (std::regex_search(line, m, key_re)) {
      std::string& k = keys[current];
      k += (k.empty() ? "" : ", ") + m[1].str();
    }
  }
  return keys;
}

}  // namespace

TEST(TopicTraits, KeyFieldsAndTypeNamesAreTheIdls) {
  const auto keys = idl_keys();
  ASSERT_FALSE(keys.empty()) << POINSOT_IDL_FILE;
  for (const pt::TopicSpec& t : pt::all_topics()) {
    SCOPED_TRACE(std::string(t.name));
    ASSERT_TRUE(t.type_name.starts_with("poinsot::"));
    const std::string idl_struct(t.type_name.substr(9));
    ASSERT_TRUE(keys.contains(idl_struct)) << "no struct " << idl_struct << " in the IDL";
    EXPECT_EQ(keys.at(idl_struct), t.key_fields);
    EXPECT_EQ(t.topic_name, "poinsot/" + std::string(t.name));
    EXPECT_EQ(t.profile_name, "poinsot." + std::string(t.name));
    EXPECT_EQ(pt::topic_from_string(t.name), t.id);
  }
}

TEST(TopicTraits, InstanceKeyIsTheKeyFieldsOnly) {
  pt::ManeuverRequest a;
  a.spacecraft_id = "sc-1";
  a.request_id = "r-1";
  pt::ManeuverRequest b = a;
  b.T_s = 42.0;  // not a key field
  b.requester = "someone else";
  EXPECT_EQ(pt::instance_key(a), pt::instance_key(b));
  b.request_id = "r-2";
  EXPECT_NE(pt::instance_key(a), pt::instance_key(b));
  // Key fields are joined with a separator, so moving characters between them is another instance.
  pt::ManeuverRequest c = a;
  c.spacecraft_id = "sc-1r";
  c.request_id = "-1";
  EXPECT_NE(pt::instance_key(a), pt::instance_key(c));

  pt::ReferenceProfile p;
  p.spacecraft_id = "sc-1";
  p.request_id = "r-1";
  pt::ReferenceProfile q = p;
  q.request_id = "r-2";  // one current profile per spacecraft: not a key
  EXPECT_EQ(pt::instance_key(p), pt::instance_key(q));

  pt::Heartbeat h;
  h.component_name = "planner";
  h.instance_name = "a";
  pt::Heartbeat g = h;
  g.instance_name = "b";
  EXPECT_NE(pt::instance_key(h), pt::instance_key(g));
}

TEST(TopicTraits, VisitReachesEachTopicsType) {
  for (const pt::TopicSpec& t : pt::all_topics()) {
    const pt::TopicId seen = pt::visit_topic(
        t.id, []<class T>(std::type_identity<T>) { return pt::topic_of_v<T>; }, pt::TopicId::heartbeat);
    EXPECT_EQ(seen, t.id) << t.name;
    EXPECT_EQ(pt::to_string(t.id), t.name);
  }
  EXPECT_EQ(pt::visit_topic(
                static_cast<pt::TopicId>(200), [](auto) { return 1; }, -1),
            -1);
}
