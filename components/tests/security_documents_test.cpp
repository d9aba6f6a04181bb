// The permissions written from the topic table, read back with tinyxml2 the way Fast DDS 2.9 reads them:
// each topic in one allow rule per direction, with that rule's partitions.
#include "cf/components/security_documents.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <map>
#include <set>
#include <string>

namespace cf::security {
namespace {

// direction ("publish"/"subscribe") -> topic -> the partitions of the first rule that names it ("" = the
// default partition), and how many rules name it.
struct Grants {
  std::map<std::string, std::map<std::string, std::set<std::string>>> partitions;
  std::map<std::string, std::map<std::string, int>> rules;
  std::string subject;
};

Grants read(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  Grants g;
  auto* grant = doc.FirstChildElement("dds")->FirstChildElement("permissions")->FirstChildElement("grant");
  g.subject = grant->FirstChildElement("subject_name")->GetText();
  for (auto* rule = grant->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
    for (const std::string dir : {"publish", "subscribe"}) {
      std::map<std::string, std::set<std::string>> in_rule;
      std::set<std::string> parts;
      for (auto* c = rule->FirstChildElement(dir.c_str()); c; c = c->NextSiblingElement(dir.c_str())) {
        auto* ps = c->FirstChildElement("partitions");
        if (ps == nullptr) parts.insert("");
        for (auto* p = ps ? ps->FirstChildElement("partition") : nullptr; p; p = p->NextSiblingElement("partition"))
          parts.insert(p->GetText());
        for (auto* t = c->FirstChildElement("topics")->FirstChildElement("topic"); t;
             t = t->NextSiblingElement("topic"))
          in_rule[t->GetText()];
      }
      for (const auto& [topic, unused] : in_rule) {
        if (g.rules[dir][topic]++ == 0) g.partitions[dir][topic] = parts;
      }
    }
  }
  return g;
}

TEST(Permissions, OnlyDroneOneWritesInDroneOnesPartitionAndNothingOfTheGrounds) {
  const Grants g = read(permissions_xml("drone1"));
  EXPECT_EQ(g.subject, "CN=drone1,O=cinefleet");
  EXPECT_EQ(g.partitions.at("publish").at("cinefleet/fleet_state"),
            (std::set<std::string>{"cinefleet.vehicle.drone1"}));
  EXPECT_EQ(g.partitions.at("publish").at("onboard/vehicle_command"),
            (std::set<std::string>{"cinefleet.vehicle.drone1"}));
  EXPECT_EQ(g.partitions.at("publish").count("cinefleet/event"), 0u);
  EXPECT_EQ(g.partitions.at("publish").count("cinefleet/plan"), 0u);
  EXPECT_EQ(g.partitions.at("publish").count("cinefleet/ground_alarm"), 0u);
  // It reads its own on-board topics only, every drone's link topics, and the ground's.
  EXPECT_EQ(g.partitions.at("subscribe").at("onboard/vehicle_state"),
            (std::set<std::string>{"cinefleet.vehicle.drone1"}));
  EXPECT_EQ(g.partitions.at("subscribe").at("cinefleet/fleet_state"), (std::set<std::string>{"cinefleet.vehicle.*"}));
  EXPECT_EQ(g.partitions.at("subscribe").at("cinefleet/plan"), (std::set<std::string>{""}));
  for (const auto& [dir, topics] : g.rules) {
    for (const auto& [topic, n] : topics) EXPECT_EQ(n, 1) << dir << " " << topic << " in several rules";
  }
}

TEST(Permissions, TheGroundWritesPlansAndEventsAndReadsEveryDronesLinkTopicsNotTheirOnBoardOnes) {
  const Grants g = read(permissions_xml("ground"));
  EXPECT_EQ(g.partitions.at("publish").at("cinefleet/plan"), (std::set<std::string>{""}));
  EXPECT_EQ(g.partitions.at("publish").at("cinefleet/event"), (std::set<std::string>{""}));
  EXPECT_EQ(g.partitions.at("publish").count("cinefleet/fleet_state"), 0u);
  EXPECT_EQ(g.partitions.at("subscribe").at("cinefleet/scheduler_status"),
            (std::set<std::string>{"cinefleet.vehicle.*"}));
  EXPECT_EQ(g.partitions.at("subscribe").count("onboard/vehicle_state"), 0u);
}

TEST(Governance, EncryptsEverythingAndAdmitsOnlyAuthenticatedParticipants) {
  const std::string x = governance_xml();
  for (const std::string tag : {"discovery_protection_kind", "liveliness_protection_kind", "rtps_protection_kind",
                                "metadata_protection_kind", "data_protection_kind"}) {
    EXPECT_NE(x.find("<" + tag + ">ENCRYPT</" + tag + ">"), std::string::npos) << tag;
  }
  EXPECT_NE(x.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(x.find("<enable_join_access_control>true"), std::string::npos);
}

}  // namespace
}  // namespace cf::security
