#pragma once
// Samples of every IDL type as JSON (for `cinefleet echo`), from the generated types themselves: no
// runtime type discovery, which is fragile in Fast DDS 2.9 (fastdds-notes section 6).
#include <nlohmann/json.hpp>

#include "cf/components/topic_table.hpp"

namespace cf::cli {

nlohmann::json to_json(const msg::Plan& m);
nlohmann::json to_json(const msg::Event& m);
nlohmann::json to_json(const msg::EventRequest& m);
nlohmann::json to_json(const msg::DroneState& m);
nlohmann::json to_json(const msg::ActionStatus& m);
nlohmann::json to_json(const msg::SchedulerStatus& m);
nlohmann::json to_json(const msg::MissionStatus& m);
nlohmann::json to_json(const msg::Alarm& m);
nlohmann::json to_json(const msg::TargetMeasurement& m);
nlohmann::json to_json(const msg::TargetEstimate& m);
nlohmann::json to_json(const msg::ConflictWarning& m);
nlohmann::json to_json(const msg::CameraState& m);
nlohmann::json to_json(const msg::CameraCommand& m);
nlohmann::json to_json(const msg::VehicleCommand& m);
nlohmann::json to_json(const msg::VehicleRefusal& m);
nlohmann::json to_json(const msg::VelocitySetpoint& m);
nlohmann::json to_json(const msg::VehicleProfile& m);
nlohmann::json to_json(const msg::ExecutorCommand& m);
nlohmann::json to_json(const msg::ExecutorStatus& m);
nlohmann::json to_json(const msg::GimbalCommand& m);
nlohmann::json to_json(const msg::GimbalState& m);
nlohmann::json to_json(const msg::GimbalOverride& m);
nlohmann::json to_json(const msg::MissionEdit& m);
nlohmann::json to_json(const msg::CameraImage& m);  // without the image: its size
nlohmann::json to_json(const msg::ImageDetections& m);
nlohmann::json to_json(const msg::MissionLog& m);  // the document as JSON, not as a string
nlohmann::json to_json(const msg::DroneTruth& m);
nlohmann::json to_json(const msg::TargetTruth& m);

}  // namespace cf::cli
