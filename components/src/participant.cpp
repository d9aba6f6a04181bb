#include "cf/components/participant.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "cf/common/log.hpp"

namespace cf::embedded {
std::string_view loopback_qos_xml();
}

namespace cf {

namespace dds = eprosima::fastdds::dds;

namespace {

Status use_discovery_servers(const Participant::Options& options, dds::DomainParticipantQos& qos) {
  namespace rtps = eprosima::fastdds::rtps;
  if (options.discovery_servers.empty()) {
    if (options.discovery_server_id >= 0)
      return make_error("dds.discovery_servers: empty, so there is no server to be");
    return {};
  }
  std::string list;
  for (const auto& s : options.discovery_servers) list += (list.empty() ? "" : ";") + s;
  rtps::RemoteServerList_t servers;
  if (!rtps::load_environment_server_info(list, servers) || servers.size() != options.discovery_servers.size()) {
    return make_error("dds.discovery_servers: expected ADDRESS:PORT entries, got '" + list + "'");
  }
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  const int id = options.discovery_server_id;
  if (id < 0) {
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers = servers;
    return {};
  }
  if (static_cast<std::size_t>(id) >= servers.size()) {
    return make_error("dds.discovery_server_id " + std::to_string(id) + ": dds.discovery_servers has " +
                      std::to_string(servers.size()) + " entries");
  }
  auto own = std::next(servers.begin(), id);
  discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::SERVER;
  qos.wire_protocol().prefix = own->guidPrefix;
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList = own->metatrafficUnicastLocatorList;
  servers.erase(own);
  discovery.m_DiscoveryServers = servers;  // the other servers, which share what their clients announce
  return {};
}

}  // namespace

Result<std::unique_ptr<Participant>> Participant::create(const Options& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (options.profiles_file.empty()) {
    const auto xml = embedded::loopback_qos_xml();
    if (factory->load_XML_profiles_string(xml.data(), xml.size()) != ReturnCode_t::RETCODE_OK) {
      return make_error("the built-in QoS profiles do not load");
    }
  } else if (factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK) {
    return make_error("QoS profiles file '" + options.profiles_file + "' does not load");
  }
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) != ReturnCode_t::RETCODE_OK) {
    return make_error("no participant QoS profile named '" + options.participant_profile + "'");
  }
  qos.name(options.name);
  for (const auto& address : options.initial_peers) {
    eprosima::fastrtps::rtps::Locator_t peer;
    if (!eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, address) || address.empty() ||
        eprosima::fastrtps::rtps::IPLocator::isAny(peer)) {
      return make_error("dds.initial_peers: '" + address + "' is not an IPv4 address");
    }
    peer.kind = LOCATOR_KIND_UDPv4;
    peer.port = 0;  // every well-known participant port of the domain on that host
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  if (auto st = use_discovery_servers(options, qos); !st) return st.error();
  std::unique_ptr<Participant> p(new Participant());
  p->domain_ = options.domain;
  p->participant_ = factory->create_participant(static_cast<dds::DomainId_t>(options.domain), qos, options.listener,
                                                dds::StatusMask::none());
  if (p->participant_ == nullptr)
    return make_error("cannot create a DDS participant on domain " + std::to_string(options.domain));
  if (p->publisher() == nullptr || p->subscriber() == nullptr)
    return make_error("cannot create DDS publisher/subscriber");
  return p;
}

namespace {

// The entity of `cache` for these partitions, created with the default QoS and them on first use.
template <typename Entity, typename Qos, typename Create>
Entity* in_partitions(std::map<std::vector<std::string>, Entity*>& cache, const std::vector<std::string>& partitions,
                      Qos qos, Create create) {
  auto& entity = cache[partitions];
  if (entity == nullptr) {
    for (const auto& name : partitions) qos.partition().push_back(name.c_str());
    entity = create(qos);
  }
  return entity;
}

}  // namespace

dds::Publisher* Participant::publisher(const std::vector<std::string>& partitions) {
  std::lock_guard lock(mutex_);
  return in_partitions(publishers_, partitions, dds::PUBLISHER_QOS_DEFAULT,
                       [this](const dds::PublisherQos& q) { return participant_->create_publisher(q); });
}

dds::Subscriber* Participant::subscriber(const std::vector<std::string>& partitions) {
  std::lock_guard lock(mutex_);
  return in_partitions(subscribers_, partitions, dds::SUBSCRIBER_QOS_DEFAULT,
                       [this](const dds::SubscriberQos& q) { return participant_->create_subscriber(q); });
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Result<dds::Topic*> Participant::topic_for(const std::string& name, dds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    return make_error("cannot register type " + type_name);
  }
  dds::Topic* t = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) return make_error("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

}  // namespace cf
