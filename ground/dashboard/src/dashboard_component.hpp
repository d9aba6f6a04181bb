#pragma once
// The dashboard component: the fleet's topics in (the view the page shows), the director's commands out
// (events, alarms, gimbal holds, the director's re-planning), and the page itself over HTTP (web_server.hpp). DDS
// samples arrive on the event loop; the HTTP threads read the view under its lock and hand commands to the loop.
#include <chrono>
#include <map>
#include <memory>
#include <mutex>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/dashboard/commands.hpp"
#include "cf/dashboard/fleet_view.hpp"
#include "studio.hpp"
#include "web_server.hpp"

namespace cf::dashboard {

class DashboardComponent final : public Component {
 public:
  DashboardComponent(ComponentContext& ctx, Mission mission) : ctx_(ctx), mission_(std::move(mission)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  // Runs on an HTTP thread: the command checked against the view, then sent from the loop.
  WebReply command(const std::string& path, const std::string& body, const std::string& who);
  // Runs on an HTTP thread: the drone's latest frame; its camera is read from the first ask until no page
  // has asked for a while (a simulator renders images only while someone reads them).
  std::optional<CameraFrame> camera(const std::string& drone);
  void watch_camera(const std::string& drone);
  void forget_unwatched_cameras();
  // On the loop: a director's hold taken, moved or handed back; and, at the resend rate, every hold
  // written again (the drone lets go of a silent one) and the holds of pages gone quiet handed back.
  void hold_gimbal(const HoldGimbal& h, const std::string& who);
  void resend_holds();
  void write_hold(const std::string& drone, const HoldGimbal& h, const std::string& who);
  template <typename F>
  void update(F&& f) {
    const std::lock_guard lock(view_mutex_);
    f(*view_);
  }

  ComponentContext& ctx_;
  Mission mission_;
  std::mutex view_mutex_;
  std::unique_ptr<FleetView> view_;
  std::map<std::uint64_t, std::pair<std::uint64_t, std::string>> pushed_;  // since -> (revision, sections' JSON)
  EventGate events_gate_;
  std::unique_ptr<Studio> studio_;     // design, preview and replays
  std::unique_ptr<TileSource> tiles_;  // when the host file names them
  std::unique_ptr<WebServer> web_;
  std::mutex camera_mutex_;
  std::map<std::string, CameraFrame> frames_;
  std::map<std::string, std::chrono::steady_clock::time_point> camera_asked_;  // by drone
  WebSettings web_settings_;
  struct Hold {
    HoldGimbal command;
    std::string who;
    std::chrono::steady_clock::time_point heard;
  };
  std::map<std::string, Hold> holds_;  // by drone; the loop's
  double hold_page_timeout_ = 2.0;
  double resend_period_ =
      0.2;  // s of mission time     // s of wall time without a page's post: its hold is handed back

  // Reads
  std::unique_ptr<Reader<msg::MissionStatus>> mission_status_in_;
  std::unique_ptr<Reader<msg::MissionLog>> mission_log_in_;  // the controller's contingencies
  std::unique_ptr<Reader<msg::DroneState>> fleet_state_in_;
  std::unique_ptr<Reader<msg::SchedulerStatus>> scheduler_status_in_;
  std::unique_ptr<Reader<msg::ActionStatus>> action_status_in_;
  std::unique_ptr<Reader<msg::Plan>> plan_in_;
  std::unique_ptr<Reader<msg::Event>> event_in_;
  std::unique_ptr<Reader<msg::Alarm>> alarm_in_;         // the drones' contingencies
  std::unique_ptr<Reader<msg::Alarm>> ground_alarm_in_;  // the director's (any tool's)
  std::unique_ptr<Reader<msg::TargetEstimate>> target_estimate_in_;
  std::unique_ptr<Reader<msg::ConflictWarning>> conflict_warning_in_;
  // On board the drones a page watches (read across the link only where the QoS routes them)
  std::map<std::string, std::unique_ptr<Reader<msg::CameraImage>>> camera_image_in_;
  std::map<std::string, std::unique_ptr<Reader<msg::ImageDetections>>> image_detections_in_;
  std::map<std::string, std::unique_ptr<Reader<msg::GimbalState>>> gimbal_state_in_;  // where its camera looks
  // Writes
  std::unique_ptr<Writer<msg::EventRequest>> event_request_out_;
  std::unique_ptr<Writer<msg::Alarm>> ground_alarm_out_;
  std::unique_ptr<Writer<msg::GimbalOverride>> gimbal_override_out_;
  std::unique_ptr<Writer<msg::MissionEdit>> mission_edit_out_;
};

}  // namespace cf::dashboard
