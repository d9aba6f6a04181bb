#pragma once
// The scheduler component of one drone: plan and events from the ground, the executor's reports and the
// vehicle state on board, the ground's mission status (the link) and alarms; orders to the shot executor;
// action and scheduler status, the plan it flies and its own alarms to the ground.
#include <memory>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/scheduler/scheduler.hpp"

namespace cf::scheduler {

class SchedulerComponent final : public Component {
 public:
  SchedulerComponent(ComponentContext& ctx, std::string drone_id) : ctx_(ctx), drone_id_(std::move(drone_id)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  void publish(const SchedulerOutputs& out);
  void publish_status();

  ComponentContext& ctx_;
  std::string drone_id_;
  std::string mission_id_;
  std::uint64_t duplicate_events_ = 0;  // copies of an event already had (a second sender, a replay)
  std::unique_ptr<Scheduler> scheduler_;
  GeoPoint origin_;

  // Reads
  std::unique_ptr<Reader<msg::Plan>> plan_in_;
  std::unique_ptr<Reader<msg::Event>> event_in_;
  std::unique_ptr<Reader<msg::ExecutorStatus>> executor_status_in_;
  std::unique_ptr<Reader<msg::DroneState>> vehicle_state_in_;
  std::unique_ptr<Reader<msg::MissionStatus>> mission_status_in_;  // the ground link's heartbeat
  std::unique_ptr<Reader<msg::Alarm>> alarm_in_;                   // the ground's (others' ignored)
  // Writes
  std::unique_ptr<Writer<msg::ExecutorCommand>> executor_command_out_;
  std::unique_ptr<Writer<msg::Alarm>> alarm_out_;
  std::unique_ptr<Writer<msg::ActionStatus>> action_status_out_;
  std::unique_ptr<Writer<msg::SchedulerStatus>> scheduler_status_out_;
  std::unique_ptr<Writer<msg::Plan>> flown_plan_out_;  // for a ground station that restarts
};

}  // namespace cf::scheduler
