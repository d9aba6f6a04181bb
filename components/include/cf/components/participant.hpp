#pragma once
// One DomainParticipant per process, its QoS from the XML profiles in deploy/qos/ (or the built-in
// loopback profile), with a publisher and a subscriber per partition set and the topics created on
// demand.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cf/common/result.hpp"
#include "cf/components/topic_table.hpp"
#include "cf/components/wire_guard.hpp"
#include "cf/components/written_counts.hpp"

namespace cf {

// Binds an IDL type to its generated PubSubType and the most bytes one of its samples may take on the
// wire (a larger one is dropped and counted: fastcdr sizes a sequence by the length it reads, so the
// bound also bounds what a forged length can allocate).
template <typename Msg>
struct MsgTraits;

class Participant {
 public:
  struct Options {
    int domain = 0;
    std::string name;
    std::string profiles_file;  // empty: built-in loopback profiles
    std::string participant_profile = "cinefleet_participant";
    // IPv4 addresses discovery announces itself to by unicast (a network without multicast: LTE), added
    // to the profile's initial peers; each covers the transport's maxInitialPeersRange participants.
    std::vector<std::string> initial_peers{};
    // Discovery through servers instead of announcements to everyone: their "ADDRESS:PORT", the position
    // in the list being the server's id (as `fastdds discovery -i ID`, whose GUID prefixes they share).
    // Empty: SIMPLE discovery.
    std::vector<std::string> discovery_servers{};
    // >= 0: this participant is the server of that id (listening on its entry of discovery_servers).
    int discovery_server_id = -1;
    // DDS Security: the PKI folder (deploy/security/make-pki.sh; empty: none) and this host's identity in
    // it. With it, the participant authenticates, is access-controlled and encrypts, or is not created.
    std::string security_dir{};
    std::string security_identity{};
    // Discovery callbacks (the CLI's `topics`); not owned, must outlive the participant.
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
    // The participant leaves the domain with its process, never before: destroying this object deletes
    // the endpoints (each unmatched on the others at once) and keeps the DDS participant until the process
    // ends in exit_without_leaving(), so no one hears it announce its departure. Fast DDS 2.9.1 can abort
    // a process that hears a participant's departure (ADR 0010); a participant that goes silent is
    // dropped when its lease ends, on the path without that race.
    bool leave_with_process = false;
  };
  static Result<std::unique_ptr<Participant>> create(const Options& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  template <typename Msg>
  Result<eprosima::fastdds::dds::Topic*> topic(const TopicSpec<Msg>& spec) {
    using Traits = MsgTraits<Msg>;
    return topic_for(std::string(spec.name),
                     eprosima::fastdds::dds::TypeSupport(
                         new GuardedPubSubType<typename Traits::PubSub>(*guard_, Traits::max_bytes)));
  }

  eprosima::fastdds::dds::DomainParticipant* dds() { return participant_; }
  // Whose a sample is: the partitions of the remote writer `publication` as discovery announced them
  // (null: a writer this participant never heard of), and whether it is one of this participant's own.
  [[nodiscard]] std::shared_ptr<const std::vector<std::string>> writer_partitions(
      const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const;
  [[nodiscard]] bool is_own(const eprosima::fastrtps::rtps::InstanceHandle_t& publication) const;
  // The publisher / subscriber in exactly these partitions (none: the default partition); null if the
  // middleware refuses one.
  eprosima::fastdds::dds::Publisher* publisher(const std::vector<std::string>& partitions = {});
  eprosima::fastdds::dds::Subscriber* subscriber(const std::vector<std::string>& partitions = {});
  [[nodiscard]] int domain() const { return domain_; }
  // The bad wire input this participant dropped: undecodable and oversized samples, foreign endpoints.
  [[nodiscard]] const WireGuard& wire() const { return *guard_; }
  // What this participant's writers wrote (logged at shutdown).
  [[nodiscard]] WrittenCounts& written() { return written_; }
  // DDS Security is on: an endpoint can also be refused by the permissions.
  [[nodiscard]] bool secure() const { return secure_; }

 private:
  class DiscoveryRelay;
  Participant();
  Result<eprosima::fastdds::dds::Topic*> topic_for(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Publisher*> publishers_;
  std::map<std::vector<std::string>, eprosima::fastdds::dds::Subscriber*> subscribers_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex mutex_;
  int domain_ = 0;
  bool secure_ = false;
  bool leave_with_process_ = false;
  std::unique_ptr<WireGuard> guard_;
  WrittenCounts written_;
  std::unique_ptr<DiscoveryRelay> relay_;  // records remote writers' partitions, then calls Options::listener
};

// Ends the process with `code` after flushing its logs and standard streams, without deleting the DDS
// participants made with Options::leave_with_process (nor running static destructors, which would).
[[noreturn]] void exit_without_leaving(int code);

#define CF_BIND_MSG_SIZED(T, MAX_BYTES)                 \
  template <>                                           \
  struct MsgTraits<cinefleet::msg::T> {                 \
    using PubSub = cinefleet::msg::T##PubSubType;       \
    static constexpr std::size_t max_bytes = MAX_BYTES; \
  };
// Statuses, commands and telemetry: a few hundred bytes; 64 KiB leaves room for long texts and lists.
#define CF_BIND_MSG(T) CF_BIND_MSG_SIZED(T, std::size_t{64} * 1024)

}  // namespace cf

#include "cinefleet/msg/conflictPubSubTypes.h"
#include "cinefleet/msg/drone_statePubSubTypes.h"
#include "cinefleet/msg/eventPubSubTypes.h"
#include "cinefleet/msg/payloadPubSubTypes.h"
#include "cinefleet/msg/planPubSubTypes.h"
#include "cinefleet/msg/statusPubSubTypes.h"
#include "cinefleet/msg/targetPubSubTypes.h"
#include "cinefleet/msg/truthPubSubTypes.h"
#include "cinefleet/msg/vehiclePubSubTypes.h"
#include "cinefleet/msg/visionPubSubTypes.h"

namespace cf {
CF_BIND_MSG_SIZED(Plan, std::size_t{256} * 1024)  // ~1 kB an action: 200 actions with long rails
CF_BIND_MSG(Event)
CF_BIND_MSG(EventRequest)
CF_BIND_MSG(DroneState)
CF_BIND_MSG(ActionStatus)
CF_BIND_MSG(SchedulerStatus)
CF_BIND_MSG(MissionStatus)
CF_BIND_MSG_SIZED(MissionLog, std::size_t{4} * 1024 * 1024)  // ~0.5 kB an action, 1 kB a contingency
CF_BIND_MSG(Alarm)
CF_BIND_MSG(TargetMeasurement)
CF_BIND_MSG(TargetEstimate)
CF_BIND_MSG(ConflictWarning)
CF_BIND_MSG(CameraState)
CF_BIND_MSG(CameraCommand)
CF_BIND_MSG(VehicleCommand)
CF_BIND_MSG(VehicleRefusal)
CF_BIND_MSG(VelocitySetpoint)
CF_BIND_MSG(VehicleProfile)
CF_BIND_MSG(ExecutorCommand)
CF_BIND_MSG(ExecutorStatus)
CF_BIND_MSG(GimbalCommand)
CF_BIND_MSG(GimbalState)
CF_BIND_MSG(GimbalOverride)
CF_BIND_MSG(MissionEdit)
CF_BIND_MSG_SIZED(CameraImage, std::size_t{8} * 1024 * 1024)  // a JPEG frame
CF_BIND_MSG(ImageDetections)
CF_BIND_MSG(DroneTruth)
CF_BIND_MSG(TargetTruth)
}  // namespace cf
