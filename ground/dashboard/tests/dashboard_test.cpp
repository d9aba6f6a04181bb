// The dashboard's logic: what the page is sent and when, who may use it, which commands go out.
#include <gtest/gtest.h>

#include "cf/dashboard/access.hpp"
#include "cf/dashboard/commands.hpp"
#include "cf/dashboard/fleet_view.hpp"

namespace cf::dashboard {
namespace {

Mission two_drones() {
  Mission m;
  m.id = "demo";
  m.drones.resize(2);
  m.drones[0].id = "drone1";
  m.drones[1].id = "drone2";
  m.drones[1].home = Vec3(10, 0, 0);
  EventSpec start;
  start.id = "START_RACE";
  EventSpec finish;
  finish.id = "FINISH";
  finish.automatic = true;
  m.events = {start, finish};
  m.map.geofence = {Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0)};
  return m;
}

HttpRequestView request(const std::string& method, const std::string& from, const std::string& host) {
  HttpRequestView r;
  r.method = method;
  r.remote_address = from;
  r.host = host;
  return r;
}

VehicleState at(const std::string& id, double x, double t) {
  VehicleState s;
  s.drone_id = id;
  s.position = Vec3(x, 0, 10);
  s.stamp = t;
  s.flight_state = FlightState::FlyingAuto;
  return s;
}

TEST(FleetView, ANewClientGetsEverySectionThenOnlyWhatChanged) {
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_mission("running", "plans sent", 1.0);
  view.on_drone_state(at("drone1", 0, 1.0));
  const auto first = view.changes_since(0);

  view.on_drone_state(at("drone1", 0.4, 1.1));  // 0.4 m: the trail keeps a point a metre
  const auto second = view.changes_since(first["revision"]);

  ASSERT_TRUE(first["sections"].contains("map"));
  EXPECT_EQ(first["sections"]["map"]["geofence"].size(), 3U);
  EXPECT_EQ(first["sections"]["mission"]["state"], "running");
  EXPECT_EQ(first["sections"]["drones"]["drone1"]["flight_state"], "flying-auto");
  EXPECT_EQ(first["sections"]["trails"]["drone1"].size(), 1U);
  EXPECT_GT(second["revision"].get<std::uint64_t>(), first["revision"].get<std::uint64_t>());
  EXPECT_EQ(second["sections"].size(), 1U) << second["sections"].dump();
  EXPECT_DOUBLE_EQ(second["sections"]["drones"]["drone1"]["position"][0].get<double>(), 0.4);
  EXPECT_TRUE(view.changes_since(second["revision"])["sections"].empty());
  EXPECT_FALSE(second["sections"].contains("trails"));  // a client extends its own after the first
}

TEST(FleetView, ADroneShowsTheActionItsSchedulerRuns) {
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_drone_state(at("drone2", 5, 3.0));
  ActionReport action;
  action.drone = "drone2";
  action.index = 1;
  action.id = "side-run";
  action.kind = ActionKind::Shoot;
  action.state = ActionState::Running;
  view.on_action(action);
  SchedulerReport scheduler;
  scheduler.drone = "drone2";
  scheduler.state = SchedulerState::Running;
  scheduler.current_action = 1;
  view.on_scheduler(scheduler);

  const auto drone = view.changes_since(0)["sections"]["drones"]["drone2"];

  EXPECT_EQ(drone["scheduler"], "running");
  EXPECT_EQ(drone["action"]["id"], "side-run");
  EXPECT_EQ(drone["action"]["state"], "running");
}

TEST(FleetView, AnEventIsRaisableByHandOnlyWhileTheMissionRunsAndUntilItIsRaised) {
  const Mission mission = two_drones();
  FleetView view(mission);

  const auto before = view.why_not_raisable("START_RACE");
  view.on_mission("running", "", 0.0);
  const auto raisable = view.raisable_events();
  view.on_event({"START_RACE", 12.5, EventSource::Manual});
  view.on_event({"START_RACE", 12.5, EventSource::Manual});  // heard again

  EXPECT_EQ(before, "the mission is loading, not running");
  EXPECT_EQ(raisable, std::vector<std::string>{"START_RACE"});  // FINISH is the detector's
  EXPECT_NE(view.why_not_raisable("FINISH").find("event detector"), std::string::npos);
  EXPECT_NE(view.why_not_raisable("START_RACE").find("raised already, at t=12.5"), std::string::npos);
  EXPECT_EQ(view.changes_since(0)["sections"]["events"]["raised"].size(), 1U);
  EXPECT_TRUE(view.raisable_events().empty());
}

TEST(Access, LoopbackNeedsNoTokenAndOtherAddressesNeedTheRightOne) {
  const AccessPolicy policy{"c0ffee"};
  const HttpRequestView local = request("GET", "127.0.0.1", "127.0.0.1:8080");
  HttpRequestView remote = request("GET", "192.0.2.7", "192.0.2.1:8080");

  const auto no_token = decide_access(policy, remote);
  remote.authorization = "Bearer c0fee";
  const auto wrong = decide_access(policy, remote);
  remote.authorization = "Bearer c0ffee";
  const auto by_header = decide_access(policy, remote);
  remote.authorization.clear();
  remote.token_parameter = "c0ffee";
  const auto by_parameter = decide_access(policy, remote);
  remote.token_parameter.clear();
  remote.cookie = "a=b; cinefleet_token=c0ffee";
  const auto by_cookie = decide_access(policy, remote);

  EXPECT_TRUE(decide_access(policy, local).allowed());
  EXPECT_EQ(no_token.status, 401);
  EXPECT_EQ(wrong.status, 401);
  EXPECT_TRUE(by_header.allowed());
  EXPECT_TRUE(by_parameter.allowed());
  EXPECT_TRUE(by_parameter.set_cookie);
  EXPECT_TRUE(by_cookie.allowed());
  EXPECT_FALSE(by_cookie.set_cookie);
  EXPECT_EQ(decide_access(AccessPolicy{}, request("GET", "192.0.2.7", "192.0.2.1:8080")).status,
            401);  // started without a token: loopback only
}

TEST(Access, ACommandFromAPageOfAnotherOriginIsForbidden) {
  const AccessPolicy policy{"c0ffee"};
  HttpRequestView post = request("POST", "127.0.0.1", "127.0.0.1:8080");
  post.origin = "http://127.0.0.1:8080";

  const auto same = decide_access(policy, post);
  post.origin = "http://evil.example";
  const auto other = decide_access(policy, post);
  post.method = "GET";
  const auto reading = decide_access(policy, post);

  EXPECT_TRUE(same.allowed());
  EXPECT_EQ(other.status, 403);
  EXPECT_NE(other.reason.find("evil.example"), std::string::npos);
  EXPECT_TRUE(reading.allowed());
  EXPECT_TRUE(is_loopback("::1"));
  EXPECT_FALSE(is_loopback("10.127.0.1"));
  EXPECT_EQ(make_token().size(), 32U);
  EXPECT_NE(make_token(), make_token());
}

TEST(Commands, MalformedBodiesAreRefusedNamingWhatIsWrong) {
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_mission("running", "", 0.0);

  const auto not_json = parse_command("/api/event", "{\"event\": ", view);
  const auto array = parse_command("/api/event", "[1]", view);
  const auto number = parse_command("/api/event", "{\"event\": 3}", view);
  const auto extra = parse_command("/api/event", "{\"event\": \"START_RACE\", \"x\": 1}", view);
  const auto no_drone = parse_command("/api/alarm", "{\"drone\": \"drone9\"}", view);
  const auto nowhere = parse_command("/api/launch", "{}", view);

  EXPECT_EQ(not_json.status, 400);
  EXPECT_EQ(not_json.error, "the body is not JSON");
  EXPECT_EQ(array.error, "the body must be a JSON object, not array");
  EXPECT_EQ(number.error, "the field 'event' must be a string, not number");
  EXPECT_EQ(extra.error, "unknown field 'x'");
  EXPECT_EQ(no_drone.error, "the mission has no drone 'drone9'");
  EXPECT_EQ(nowhere.status, 404);
  for (const auto* p : {&not_json, &array, &number, &extra, &no_drone, &nowhere}) EXPECT_FALSE(p->command);
}

TEST(Commands, AnEventGoesOutOnceAndAnAlarmForAllDronesHasNoDrone) {
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_mission("running", "", 0.0);
  EventGate gate;

  const auto event = parse_command("/api/event", "{\"event\": \"START_RACE\"}", view);
  const auto first = gate.admit("START_RACE", view);
  const auto second = gate.admit("START_RACE", view);
  const auto alarm = parse_command("/api/alarm", "{\"drone\": null}", view);

  ASSERT_TRUE(event.command);
  EXPECT_EQ(std::get<RaiseEvent>(*event.command).event, "START_RACE");
  EXPECT_EQ(first, "");
  EXPECT_EQ(second, "START_RACE was requested already: it goes out once");
  ASSERT_TRUE(alarm.command);
  EXPECT_EQ(std::get<RaiseAlarm>(*alarm.command).drone, "");
  EXPECT_EQ(std::get<RaiseAlarm>(*alarm.command).message, "the director's alarm (dashboard)");
}

}  // namespace
}  // namespace cf::dashboard
