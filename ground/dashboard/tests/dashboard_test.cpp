// The dashboard's logic: what the page is sent and when, who may use it, which commands go out.
#include <gtest/gtest.h>

#include "cf/dashboard/access.hpp"
#include "cf/dashboard/commands.hpp"
#include "cf/dashboard/fleet_view.hpp"
#include "view_samples.hpp"

namespace cf::dashboard {
namespace {

Mission two_drones() {
  Mission m = test::demo_drones(2);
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

TEST(FleetView, ANewClientGetsEverySectionThenOnlyWhatChanged) {
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_mission("running", "plans sent", 1.0);
  view.on_drone_state(test::flying_at("drone1", 0, 1.0));
  const auto first = view.changes_since(0);

  view.on_drone_state(test::flying_at("drone1", 0.4, 1.1));  // 0.4 m: the trail keeps a point a metre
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
  view.on_drone_state(test::flying_at("drone2", 5, 3.0));
  view.on_action(test::running_shot("drone2", 1, "side-run"));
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

TEST(Commands, TheGimbalIsHeldByOneDirectorAtATimeWithinTheSticksRange) {
  // Arrange: drone1's gimbal held by page A.
  const Mission mission = two_drones();
  FleetView view(mission);
  view.on_hand("drone1", HandView{"127.0.0.1 page A", 12.0, 2.0, false});
  // Act
  const auto by_a = parse_command("/api/gimbal", R"({"drone": "drone1", "taken": true, "pan": 0.5, "zoom": 3})", view,
                                  "127.0.0.1 page A");
  const auto by_b = parse_command("/api/gimbal", R"({"drone": "drone1", "taken": true})", view, "127.0.0.1 page B");
  const auto too_fast = parse_command("/api/gimbal", R"({"drone": "drone2", "taken": true, "tilt": 2.0})", view, "B");
  const auto zoom_out = parse_command("/api/gimbal", R"({"drone": "drone2", "taken": true, "zoom": 0.5})", view, "B");
  const auto word = parse_command("/api/gimbal", R"({"drone": "drone2", "taken": "yes"})", view, "B");
  const auto not_held = parse_command("/api/gimbal", R"({"drone": "drone2", "taken": false})", view, "B");
  // Assert
  ASSERT_TRUE(by_a.command);
  const auto& hold = std::get<HoldGimbal>(*by_a.command);
  EXPECT_TRUE(hold.taken);
  EXPECT_DOUBLE_EQ(hold.pan, 0.5);
  EXPECT_DOUBLE_EQ(hold.tilt, 0.0);
  EXPECT_DOUBLE_EQ(hold.zoom, 3.0);
  EXPECT_TRUE(hold.autofocus);
  EXPECT_EQ(by_b.status, 409);
  EXPECT_EQ(by_b.error, "drone1's gimbal is held by 127.0.0.1 page A since t=12.0 s");
  EXPECT_EQ(too_fast.status, 400);
  EXPECT_EQ(too_fast.error, "the field 'tilt' is 2.0, outside [-1.5, 1.5]");
  EXPECT_EQ(zoom_out.error, "the field 'zoom' is 0.5, outside [1.0, 8.0]");
  EXPECT_EQ(word.error, "the field 'taken' must be true or false, not string");
  EXPECT_EQ(not_held.status, 409);
  EXPECT_EQ(not_held.error, "drone2's gimbal is not held by hand");
}

TEST(Commands, ADroneOrAShotIsTakenOutOnceWhileTheMissionRunsAndARunningShotIsNot) {
  // Arrange: drone1 runs shot "lat"; "later" is planned.
  Mission mission = two_drones();
  mission.shots.resize(2);
  mission.shots[0].id = "lat";
  mission.shots[1].id = "later";
  FleetView view(mission);
  const auto idle = parse_command("/api/take_out", R"({"drone": "drone2"})", view);
  view.on_mission("running", "", 0.0);
  view.on_action(test::running_shot("drone1", 2, "lat"));
  // Act
  const auto drone = parse_command("/api/take_out", R"({"drone": "drone2"})", view);
  view.on_taken_out("drone", "drone2", "127.0.0.1 page A", 40.0);
  const auto twice = parse_command("/api/take_out", R"({"drone": "drone2"})", view);
  const auto shot = parse_command("/api/take_out", R"({"shot": "later"})", view);
  const auto flying = parse_command("/api/take_out", R"({"shot": "lat"})", view);
  const auto both = parse_command("/api/take_out", R"({"shot": "later", "drone": "drone1"})", view);
  const auto nothing = parse_command("/api/take_out", R"({"shot": "nope"})", view);
  // Assert
  EXPECT_EQ(idle.status, 409);
  EXPECT_EQ(idle.error, "the mission is loading, not running");
  ASSERT_TRUE(drone.command);
  EXPECT_EQ(std::get<TakeOut>(*drone.command).kind, "drone");
  EXPECT_EQ(twice.status, 409);
  EXPECT_EQ(twice.error, "drone2 was taken out already");
  ASSERT_TRUE(shot.command);
  EXPECT_EQ(std::get<TakeOut>(*shot.command).id, "later");
  EXPECT_EQ(flying.status, 409);
  EXPECT_EQ(flying.error.rfind("lat is running on drone1", 0), 0U) << flying.error;
  EXPECT_EQ(both.status, 400);
  EXPECT_EQ(both.error, "name one 'drone' or one 'shot'");
  EXPECT_EQ(nothing.status, 400);
  EXPECT_EQ(nothing.error, "the mission has no shot 'nope'");
  EXPECT_EQ(view.changes_since(0)["sections"]["taken_out"][0]["who"], "127.0.0.1 page A");
}

TEST(FleetView, TheControllersContingenciesComeFromItsLogAndChangeTheViewOnlyWhenTheyChange) {
  // Arrange
  const Mission mission = two_drones();
  FleetView view(mission);
  const nlohmann::json records = nlohmann::json::parse(
      R"js([{"time": 31.7, "drone": "drone2", "kind": "lost", "message": "no scheduler status for 1.6 s"},
            {"time": 31.8, "drone": "", "kind": "re-planned", "message": "late -> drone1 (revision 3)"}])js");
  // Act
  view.on_contingencies(records);
  const auto after_first = view.revision();
  view.on_contingencies(records);  // the same log published again
  // Assert
  EXPECT_EQ(view.revision(), after_first);
  const auto section = view.changes_since(0)["sections"]["contingencies"];
  ASSERT_EQ(section.size(), 2U);
  EXPECT_EQ(section[1]["kind"], "re-planned");
  EXPECT_DOUBLE_EQ(section[0]["time"].get<double>(), 31.7);
}

TEST(FleetView, TheHandsSectionShowsWhoHoldsWhichGimbalUntilHandedBack) {
  // Arrange
  const Mission mission = two_drones();
  FleetView view(mission);
  const auto before = view.revision();
  // Act
  view.on_hand("drone2", HandView{"10.0.0.7 page Q", 30.0, 1.0, true});
  const auto held = view.changes_since(before);
  view.on_hand("drone2", std::nullopt);
  const auto back = view.changes_since(held["revision"].get<std::uint64_t>());
  // Assert
  EXPECT_EQ(held["sections"]["hands"]["drone2"]["who"], "10.0.0.7 page Q");
  EXPECT_TRUE(back["sections"]["hands"].empty()) << back.dump();
  EXPECT_EQ(view.hand("drone2"), nullptr);
}

}  // namespace
}  // namespace cf::dashboard
