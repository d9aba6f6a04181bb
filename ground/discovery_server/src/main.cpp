// cinefleet-discovery-server: a DDS discovery server (Fast DDS's SERVER protocol, the GUID prefix of
// `fastdds discovery -i ID`) for networks without multicast, logging who joins and leaves.
#include <chrono>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <mutex>
#include <sstream>

#include "cf/common/log.hpp"
#include "cf/components/runner.hpp"
#include "cf/discovery_server/participant_roster.hpp"

namespace cf::embedded {
std::string_view discovery_server_defaults();
}

namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// Discovery callbacks come on a DDS thread; the roster is shared with the component's loop.
class RosterListener final : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::ostringstream guid;
    guid << info.info.m_guid.guidPrefix;
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    std::string line;
    {
      std::lock_guard lock(mutex_);
      switch (info.status) {
        case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
          line = roster_.joined(guid.str(), info.info.m_participantName.to_string(), now);
          break;
        case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
          line = roster_.left(guid.str(), "removed", now);
          break;
        case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
          line = roster_.left(guid.str(), "lease expired", now);
          break;
        default:
          break;
      }
    }
    if (!line.empty()) spdlog::info("{}", line);
  }
  std::string summary() {
    std::lock_guard lock(mutex_);
    return roster_.summary();
  }

 private:
  std::mutex mutex_;
  cf::discovery_server::ParticipantRoster roster_;
};

class DiscoveryServerComponent final : public cf::Component {
 public:
  DiscoveryServerComponent(cf::ComponentContext& ctx, RosterListener& roster) : ctx_(ctx), roster_(roster) {}
  cf::Status configure() override {
    cf::ConfigReader r(ctx_.config);
    summary_period_ = r.get<double>("discovery_server.summary_period") * ctx_.clock.rate();
    return r.status();
  }
  cf::Status activate() override {
    ctx_.loop.every(summary_period_, [this] { spdlog::info("{}", roster_.summary()); });
    return {};
  }
  void deactivate() override {}

 private:
  cf::ComponentContext& ctx_;
  RosterListener& roster_;
  double summary_period_ = 30.0;
};

}  // namespace

int main(int argc, char** argv) {
  cf::ComponentMain main("discovery-server", "Serves DDS discovery to the hosts of a network without multicast",
                         cf::embedded::discovery_server_defaults());
  RosterListener roster;  // outlives the participant
  main.set_participant_options([&](const cf::Config& config, cf::Participant::Options& o) {
    const auto id = config.get<int>("discovery_server.id");
    o.discovery_server_id = id.ok() ? id.value() : -1;
    o.listener = &roster;
  });
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new DiscoveryServerComponent(ctx, roster));
  });
}
