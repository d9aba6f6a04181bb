#pragma once
// The mission controller component: plans and events out, scheduler/action status and fleet telemetry in,
// mission status out; keeps the mission log the report is made from.
#include <memory>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/mission_controller/conflict_log.hpp"
#include "cf/mission_controller/hand_log.hpp"
#include "cf/mission_controller/mission_controller.hpp"

namespace cf::mission_controller {

class MissionControllerComponent final : public Component {
 public:
  MissionControllerComponent(ComponentContext& ctx, Mission mission, std::string log_file)
      : ctx_(ctx), mission_(std::move(mission)), log_file_(std::move(log_file)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  void publish(const ControllerOutputs& out);
  // At mission time 0, or once every drone's vehicle timing is in (or its wait is over): the plan made
  // with each drone's own timing, sent.
  void start_when_timed();
  void plan_with_vehicle_timing();
  void publish_status();
  void publish_log();
  [[nodiscard]] nlohmann::json log_document() const;
  void write_log() const;

  ComponentContext& ctx_;
  Mission mission_;
  std::string log_file_;
  std::unique_ptr<MissionController> controller_;
  ConflictLog conflicts_;
  HandLog hands_;              // the director's holds of the gimbals
  std::string published_log_;  // the document last published, so an unchanged one is not sent again
  std::uint32_t log_revision_ = 0;
  std::map<std::string, VehicleTiming> vehicle_timing_;  // by drone, as each vehicle layer announced it
  bool started_ = false;
  double timing_deadline_ = 0.0;  // mission time the plans stop waiting for the drones' timing

  // Reads
  std::unique_ptr<Reader<msg::EventRequest>> event_request_in_;
  std::unique_ptr<Reader<msg::MissionEdit>> mission_edit_in_;  // the director's re-planning
  std::unique_ptr<Reader<msg::SchedulerStatus>> scheduler_status_in_;
  std::unique_ptr<Reader<msg::Plan>> flown_plan_in_;  // what each drone flies, for a restarted controller
  std::unique_ptr<Reader<msg::ActionStatus>> action_status_in_;
  std::unique_ptr<Reader<msg::DroneState>> fleet_state_in_;
  std::unique_ptr<Reader<msg::Alarm>> alarm_in_;                       // the drones' contingencies, for the log
  std::unique_ptr<Reader<msg::Alarm>> ground_alarm_in_;                // the director's, for the log
  std::unique_ptr<Reader<msg::ConflictWarning>> conflict_warning_in_;  // for the log
  std::unique_ptr<Reader<msg::GimbalOverride>> gimbal_override_in_;    // the director's holds, for the log
  std::unique_ptr<Reader<msg::VehicleProfile>> vehicle_profile_in_;    // each drone's vehicle timing
  // Writes
  std::unique_ptr<Writer<msg::Plan>> plan_out_;
  std::unique_ptr<Writer<msg::Event>> event_out_;
  std::unique_ptr<Writer<msg::MissionStatus>> mission_status_out_;
  std::unique_ptr<Writer<msg::MissionLog>> mission_log_out_;  // the log's document, for recordings
};

}  // namespace cf::mission_controller
