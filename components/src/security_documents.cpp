#include "cf/components/security_documents.hpp"

#include <vector>

#include "cf/components/topic_table.hpp"

namespace cf::security {
namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

// Topics of a scope; `link`: only those that cross the radio link (cinefleet/*), or only those that do not.
std::vector<std::string> topic_names(TopicScope scope, int link) {
  std::vector<std::string> out;
  topics::for_each_topic([&](const auto& spec) {
    const bool crosses = crosses_link(spec.name);
    if (spec.scope == scope && (link < 0 || crosses == (link == 1))) out.emplace_back(spec.name);
  });
  return out;
}

constexpr int kAny = -1, kOffLink = 0, kLink = 1;

std::string criteria(const char* kind, const std::vector<std::string>& names, const std::string& partition) {
  std::string x = std::string("<") + kind + "><topics>";
  for (const auto& n : names) x += "<topic>" + n + "</topic>";
  x += "</topics>";
  if (!partition.empty()) x += "<partitions><partition>" + partition + "</partition></partitions>";
  return x + "</" + kind + ">";
}

std::string rule(const std::string& body) {
  return "<allow_rule>" + std::string(kDomains) + body + "</allow_rule>";
}

}  // namespace

std::string subject_of(const std::string& host) {
  return "CN=" + host + ",O=cinefleet";
}

std::string openssl_subject_of(const std::string& host) {
  return "/O=cinefleet/CN=" + host;
}

std::string governance_xml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules><domain_rule>
    )" + std::string(kDomains) +
         R"(
    <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
    <enable_join_access_control>true</enable_join_access_control>
    <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
    <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
    <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
    <topic_access_rules><topic_rule>
      <topic_expression>*</topic_expression>
      <enable_discovery_protection>true</enable_discovery_protection>
      <enable_liveliness_protection>true</enable_liveliness_protection>
      <enable_read_access_control>true</enable_read_access_control>
      <enable_write_access_control>true</enable_write_access_control>
      <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
      <data_protection_kind>ENCRYPT</data_protection_kind>
    </topic_rule></topic_access_rules>
  </domain_rule></domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const std::string& host) {
  const auto fleet = topic_names(TopicScope::Fleet, kAny);
  const auto drones_link = topic_names(TopicScope::Vehicle, kLink);
  std::string rules;
  if (host == "ground") {
    rules = rule(criteria("publish", fleet, "") + criteria("subscribe", fleet, "")) +
            rule(criteria("subscribe", drones_link, std::string(kAnyVehiclePartition)));
  } else {
    const std::string own = vehicle_partition(host);
    rules = rule(criteria("publish", topic_names(TopicScope::Vehicle, kAny), own) +
                 criteria("subscribe", topic_names(TopicScope::Vehicle, kOffLink), own)) +
            rule(criteria("subscribe", drones_link, std::string(kAnyVehiclePartition))) +
            rule(criteria("subscribe", fleet, ""));
  }
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions><grant name=")" +
         host + R"(">
    <subject_name>)" +
         subject_of(host) + R"(</subject_name>
    <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2036-01-01T00:00:00</not_after></validity>
    )" + rules +
         R"(
    <default>DENY</default>
  </grant></permissions>
</dds>
)";
}

}  // namespace cf::security
