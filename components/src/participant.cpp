#include "cf/components/participant.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastrtps/config.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>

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

// The built-in plugins (authentication PKI-DH, access control, AES-GCM) on the files of `dir`; the
// statistics build's fastdds.physical_data.* (host, user, process id, sent in clear) dropped.
Status use_security(const Participant::Options& options, dds::DomainParticipantQos& qos) {
  namespace fs = std::filesystem;
  if (options.security_identity.empty())
    return make_error("dds.security.identity: empty (whose certificate? ground or a drone id)");
  if (!options.discovery_servers.empty())
    return make_error(
        "dds.security with dds.discovery_servers: not supported (Fast DDS 2.9's server is not "
        "secured here); use dds.initial_peers");
  const fs::path dir = fs::absolute(options.security_dir);
  const fs::path own = dir / options.security_identity;
  const std::vector<std::pair<std::string, fs::path>> files{
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", dir / "identity_ca_cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", own / "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", own / "key.pem"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", dir / "permissions_ca_cert.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", dir / "governance.smime"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", own / "permissions.smime"}};
  auto& props = qos.properties().properties();
  props.erase(std::remove_if(props.begin(), props.end(),
                             [](const auto& p) { return p.name().rfind("fastdds.physical_data.", 0) == 0; }),
              props.end());
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const auto& [name, path] : files) {
    if (!fs::is_regular_file(path))
      return make_error("dds.security: " + path.string() + " (" + name + ") does not exist");
    props.emplace_back(name, "file://" + path.string());
  }
  return {};
}

// Topic name -> type name of every topic in the table.
std::map<std::string, std::string> table_types() {
  std::map<std::string, std::string> types;
  topics::for_each_topic([&](const auto& spec) {
    using Msg = typename std::decay_t<decltype(spec)>::MsgType;
    const typename MsgTraits<Msg>::PubSub type;
    types[std::string(spec.name)] = type.getName();
  });
  return types;
}

// A participant that authenticates has a GUID prefix derived from its certificate; a host-based one
// (01.0f...) means the plugins were not loaded, which Fast DDS does not report (a misspelled plugin name
// gives a participant without security).
bool authenticated_prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  return !(prefix.value[0] == 0x01 && prefix.value[1] == 0x0f);
}

}  // namespace

// Discovery callbacks come before the endpoints they announce are matched (PDP::addWriterProxyData, then
// the pairing), so a writer's partitions are known before its first sample can arrive.
class Participant::DiscoveryRelay final : public dds::DomainParticipantListener {
 public:
  DiscoveryRelay(dds::DomainParticipantListener* next, WireGuard& guard) : next_(next), guard_(guard) {}
  // Forwards nothing more to the options' listener, which may go before the DDS participant does; waits
  // for a callback being forwarded.
  void detach() {
    std::lock_guard lock(forward_mutex_);
    next_ = nullptr;
  }
  void on_participant_discovery(dds::DomainParticipant* p,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    forward([&](dds::DomainParticipantListener& next) { next.on_participant_discovery(p, std::move(info)); });
  }
  void on_subscriber_discovery(dds::DomainParticipant* p,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER)
      guard_.remote_endpoint(info.info.topicName().to_string(), info.info.typeName().to_string(), "reader");
    forward([&](dds::DomainParticipantListener& next) { next.on_subscriber_discovery(p, std::move(info)); });
  }
  void on_publisher_discovery(dds::DomainParticipant* p,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    // Kept after the writer goes: its last samples may still wait in a reader's queue.
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER)
      guard_.remote_endpoint(info.info.topicName().to_string(), info.info.typeName().to_string(), "writer");
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
        info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER) {
      auto names = std::make_shared<std::vector<std::string>>();
      for (const auto& name : info.info.m_qos.m_partition.names()) names->push_back(name);
      std::lock_guard lock(mutex_);
      writers_[info.info.guid()] = std::move(names);
    }
    forward([&](dds::DomainParticipantListener& next) { next.on_publisher_discovery(p, std::move(info)); });
  }
#if HAVE_SECURITY
  void onParticipantAuthentication(dds::DomainParticipant* p,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    if (info.status == Info::AUTHORIZED_PARTICIPANT) {
      spdlog::debug("security: participant {} authenticated", guid.str());
    } else if (const auto n = ++refused_; n <= 5 || n % 100 == 0) {
      spdlog::warn("security: participant {} refused (no valid certificate or permissions; #{})", guid.str(), n);
    }
    forward([&](dds::DomainParticipantListener& next) { next.onParticipantAuthentication(p, std::move(info)); });
  }
#endif
  [[nodiscard]] std::shared_ptr<const std::vector<std::string>> partitions(
      const eprosima::fastrtps::rtps::GUID_t& writer) const {
    std::lock_guard lock(mutex_);
    const auto it = writers_.find(writer);
    return it == writers_.end() ? nullptr : it->second;
  }

 private:
  template <typename Fn>
  void forward(Fn&& fn) {
    std::lock_guard lock(forward_mutex_);
    if (next_ != nullptr) std::forward<Fn>(fn)(*next_);
  }
  std::mutex forward_mutex_;
  dds::DomainParticipantListener* next_;
  WireGuard& guard_;
  std::atomic<std::uint64_t> refused_{0};
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::shared_ptr<const std::vector<std::string>>> writers_;
};

Participant::Participant() = default;

std::shared_ptr<const std::vector<std::string>> Participant::writer_partitions(
    const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const {
  return relay_->partitions(eprosima::fastrtps::rtps::iHandle2GUID(publication));
}

bool Participant::is_own(const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const {
  return eprosima::fastrtps::rtps::iHandle2GUID(publication).guidPrefix == participant_->guid().guidPrefix;
}

Result<std::unique_ptr<Participant>> Participant::create(const Options& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // A second participant of the process (a test tool's) finds the profiles loaded, those of the first:
  // loading them again only makes Fast DDS log an error per profile.
  dds::DomainParticipantQos loaded;
  const bool known =
      factory->get_participant_qos_from_profile(options.participant_profile, loaded) == ReturnCode_t::RETCODE_OK;
  if (!known && options.profiles_file.empty()) {
    const auto xml = embedded::loopback_qos_xml();
    if (factory->load_XML_profiles_string(xml.data(), xml.size()) != ReturnCode_t::RETCODE_OK) {
      return make_error("the built-in QoS profiles do not load");
    }
  } else if (!known && factory->load_XML_profiles_file(options.profiles_file) != ReturnCode_t::RETCODE_OK) {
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
  const bool secure = !options.security_dir.empty();
  if (secure) {
    if (auto st = use_security(options, qos); !st) return st.error();
  }
  std::unique_ptr<Participant> p(new Participant());
  p->domain_ = options.domain;
  p->secure_ = secure;
  p->leave_with_process_ = options.leave_with_process;
  p->guard_ = std::make_unique<WireGuard>(table_types());
  p->relay_ = std::make_unique<DiscoveryRelay>(options.listener, *p->guard_);
  p->participant_ = factory->create_participant(static_cast<dds::DomainId_t>(options.domain), qos, p->relay_.get(),
                                                dds::StatusMask::none());
  if (p->participant_ == nullptr) {
    return make_error("cannot create a DDS participant on domain " + std::to_string(options.domain) +
                      (secure ? " with security (check the PKI: openssl verify / openssl smime -verify, "
                                "deploy/security/make-pki.sh --check)"
                              : ""));
  }
  if (secure && !authenticated_prefix(p->participant_->guid().guidPrefix)) {
    return make_error(
        "DDS Security is not active on this participant (host-based GUID prefix): refusing to "
        "start without it");
  }
  if (secure) {
    std::ostringstream prefix;
    prefix << p->participant_->guid().guidPrefix;
    spdlog::info("DDS Security active: identity {}, GUID prefix {} (from its certificate)", options.security_identity,
                 prefix.str());
  }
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
  if (leave_with_process_) {
    // The DDS participant stays until the process ends (exit_without_leaving) and may still call its
    // listener, which records into the guard: both stay too.
    relay_->detach();
    participant_->delete_contained_entities();
    static_cast<void>(relay_.release());
    static_cast<void>(guard_.release());
    return;
  }
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void exit_without_leaving(int code) {
  spdlog::shutdown();  // flushes every log file
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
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
