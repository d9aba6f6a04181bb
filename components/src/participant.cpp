#include "cf/components/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/utils/IPLocator.h>

#include "cf/common/log.hpp"

namespace cf::embedded {
std::string_view loopback_qos_xml();
}

namespace cf {

namespace dds = eprosima::fastdds::dds;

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

dds::Publisher* Participant::publisher(const std::vector<std::string>& partitions) {
  std::lock_guard lock(mutex_);
  auto& publisher = publishers_[partitions];
  if (publisher == nullptr) {
    dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
    for (const auto& name : partitions) qos.partition().push_back(name.c_str());
    publisher = participant_->create_publisher(qos);
  }
  return publisher;
}

dds::Subscriber* Participant::subscriber(const std::vector<std::string>& partitions) {
  std::lock_guard lock(mutex_);
  auto& subscriber = subscribers_[partitions];
  if (subscriber == nullptr) {
    dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
    for (const auto& name : partitions) qos.partition().push_back(name.c_str());
    subscriber = participant_->create_subscriber(qos);
  }
  return subscriber;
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
