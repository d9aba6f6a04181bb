#include "cf/mission_controller/mission_controller.hpp"

#include <gtest/gtest.h>

#include "cf/common/mission_loader.hpp"
#include "cf/test/support.hpp"

namespace cf::mission_controller {
namespace {

struct Fixture {
  Mission mission;
  planner::MissionPlan plan;
  Fixture() {
    mission = *load_mission_file(test::source("missions/demo.yaml")).mission;
    plan = *planner::plan_mission(mission, planner::PlannerSettings{});
  }
};

ControllerSettings scheduled_run() {
  ControllerSettings s;
  s.schedule_events = true;
  return s;
}

VehicleState landed(const std::string& id) {
  VehicleState s;
  s.drone_id = id;
  s.flight_state = FlightState::LandedDisarmed;
  return s;
}

TEST(MissionController, SendsEveryPlanAtStart) {
  Fixture f;
  MissionController mc(f.mission, f.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  EXPECT_EQ(out.plans.size(), 2u);
  EXPECT_EQ(mc.state(), MissionState::Running);
}

TEST(MissionController, RaisesEachEventOnceAndRefusesUnknownOnes) {
  Fixture f;
  MissionController mc(f.mission, f.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  mc.request_event({"START_RACE", 12.5, EventSource::Manual}, "cli", 12.5, out);
  mc.request_event({"START_RACE", 13.0, EventSource::Manual}, "cli", 13.0, out);
  mc.request_event({"NOPE", 13.0, EventSource::Manual}, "cli", 13.0, out);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_DOUBLE_EQ(out.events[0].time, 12.5);
  ASSERT_EQ(out.notices.size(), 2u);
  EXPECT_NE(out.notices[0].find("already raised"), std::string::npos);
  EXPECT_NE(out.notices[1].find("the mission has no such event"), std::string::npos);
}

TEST(MissionController, AnAutoEventIsRaisedAtTheTimeItsTargetReachedThePoint) {
  Fixture f;
  EventSpec finish;
  finish.id = "FINISH";
  finish.automatic = true;
  finish.when_target = "boat1";
  f.mission.events.push_back(finish);
  MissionController mc(f.mission, f.plan, scheduled_run());
  ControllerOutputs out;
  mc.start(0.0, out);
  mc.tick(500.0, out);  // a scheduled run never raises an auto event by its expected time
  out = ControllerOutputs{};
  mc.request_event({"FINISH", 41.2, EventSource::Auto}, "event-detector", 41.3, out);
  mc.request_event({"START_RACE", 41.2, EventSource::Auto}, "event-detector", 41.3, out);  // START_RACE is manual
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].id, "FINISH");
  EXPECT_DOUBLE_EQ(out.events[0].time, 41.2);  // when it happened, not when the request arrived
  EXPECT_EQ(out.events[0].source, EventSource::Auto);
  ASSERT_EQ(out.notices.size(), 1u);
  EXPECT_NE(out.notices[0].find("triggers it manually"), std::string::npos);
  out = ControllerOutputs{};
  mc.request_event({"FINISH", 45.0, EventSource::Auto}, "event-detector", 45.0, out);
  EXPECT_TRUE(out.events.empty());  // once
}

TEST(MissionController, ScheduledRunRaisesManualEventsAtTheirExpectedTime) {
  Fixture f;
  MissionController mc(f.mission, f.plan, scheduled_run());
  ControllerOutputs out;
  mc.start(0.0, out);
  mc.tick(24.9, out);
  EXPECT_TRUE(out.events.empty());
  mc.tick(25.0, out);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].source, EventSource::Scheduled);
}

TEST(MissionController, CompletesOnlyWhenEveryDroneLandedWithEveryShotDone) {
  Fixture f;
  MissionController mc(f.mission, f.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  for (const auto& p : f.plan.plans) {
    mc.on_scheduler_status(p.drone_id, SchedulerState::Completed, "", -1, 90, out);
    mc.on_drone_state(landed(p.drone_id), 90);
  }
  mc.tick(90, out);
  EXPECT_EQ(mc.state(), MissionState::Failed);  // no shot reported done
  MissionController ok(f.mission, f.plan, ControllerSettings{});
  ok.start(0.0, out);
  for (const auto& p : f.plan.plans) {
    for (const auto& a : p.actions)
      ok.on_action_status({p.drone_id, a.index, a.id, a.kind, ActionState::Done, 1, 2, -1, 0, ""}, 80, out);
    ok.on_scheduler_status(p.drone_id, SchedulerState::Completed, "", -1, 90, out);
    ok.tick(90, out);
    EXPECT_EQ(ok.state(), MissionState::Running);  // not until the drone has landed
    ok.on_drone_state(landed(p.drone_id), 91);
  }
  ok.tick(91, out);
  EXPECT_EQ(ok.state(), MissionState::Completed);
  EXPECT_EQ(ok.log()["state"], "completed");
}

}  // namespace
}  // namespace cf::mission_controller
