#include "cf/mission_controller/mission_controller.hpp"

#include <gtest/gtest.h>

#include "cf/common/mission/mission_loader.hpp"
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

SchedulerReport status(const std::string& id, SchedulerState state, long current, std::uint32_t revision = 1) {
  SchedulerReport r;
  r.drone = id;
  r.state = state;
  r.current_action = current;
  r.revision = revision;
  return r;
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

// What a controller running demo.yaml with these leads sends of START_RACE (expected at 25 s): whether
// nothing by the tick at `before`, and what the tick at `at` sends.
struct TickedEvents {
  bool none_before = false;
  std::vector<MissionEvent> at;
};
TickedEvents scheduled_events(const Fixture& f, const ControllerSettings& s, double before, double at) {
  MissionController mc(f.mission, f.plan, s);
  ControllerOutputs out;
  mc.start(0.0, out);
  mc.tick(before, out);
  TickedEvents r;
  r.none_before = out.events.empty();
  mc.tick(at, out);
  r.at = out.events;
  return r;
}

TEST(MissionController, WithALeadEventsTheGroundTimesAreSentThatLongBeforeTheirTime) {
  // Arrange: a 0.4 s lead (an LTE link); START_RACE is expected at 25 s.
  Fixture f;
  ControllerSettings s = scheduled_run();
  s.event_lead = 0.4;
  // Act: ticks at 24.5 s and 24.6 s; then a second mission's director asks for it at 30 s.
  const TickedEvents scheduled = scheduled_events(f, s, 24.5, 24.6);
  MissionController manual(f.mission, f.plan, s);
  ControllerOutputs manual_out;
  manual.start(0.0, manual_out);
  manual.request_event({"START_RACE", 30.0, EventSource::Manual}, "cli", 30.0, manual_out);
  // Assert: sent 0.4 s ahead, with the time it takes effect.
  EXPECT_TRUE(scheduled.none_before);
  ASSERT_EQ(scheduled.at.size(), 1u);
  EXPECT_NEAR(scheduled.at[0].time, 25.0, 1e-9);
  ASSERT_EQ(manual_out.events.size(), 1u);
  EXPECT_NEAR(manual_out.events[0].time, 30.4, 1e-9);
}

TEST(MissionController, AnEventTheMissionTimesIsSentTheScheduledLeadAheadWithItsExpectedTime) {
  // Arrange: LTE's leads, 0.4 s for the director's events and 2 s for those the mission times;
  // START_RACE is expected at 25 s.
  Fixture f;
  ControllerSettings s = scheduled_run();
  s.event_lead = 0.4;
  s.scheduled_event_lead = 2.0;
  // Act: ticks at 22.9 s and 23.05 s.
  const TickedEvents sent = scheduled_events(f, s, 22.9, 23.05);
  // Assert: sent 1.95 s ahead, carrying 25 s (not the tick's time plus a lead).
  EXPECT_TRUE(sent.none_before);
  ASSERT_EQ(sent.at.size(), 1u);
  EXPECT_NEAR(sent.at[0].time, 25.0, 1e-9);
}

TEST(MissionController, CompletesOnlyWhenEveryDroneLandedWithEveryShotDone) {
  Fixture f;
  MissionController mc(f.mission, f.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  for (const auto& p : f.plan.plans) {
    mc.on_scheduler_status(status(p.drone_id, SchedulerState::Completed, -1), 90, out);
    mc.on_drone_state(landed(p.drone_id), 90);
  }
  mc.tick(90, out);
  EXPECT_EQ(mc.state(), MissionState::Failed);  // no shot reported done
  MissionController ok(f.mission, f.plan, ControllerSettings{});
  ok.start(0.0, out);
  for (const auto& p : f.plan.plans) {
    for (const auto& a : p.actions)
      ok.on_action_status({p.drone_id, a.index, a.id, a.kind, ActionState::Done, 1, 2, -1, 0, ""}, 80, out);
    ok.on_scheduler_status(status(p.drone_id, SchedulerState::Completed, -1), 90, out);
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

namespace cf::mission_controller {
namespace {

// Two drones, "a" and "b" on GO (30 s) pinned one each, "late" on LATE (200 s) for either.
Mission two_drones_and_a_late_shot() {
  const std::string shot =
      ", duration: 10, rt: {mode: virtual-traj, path: [{x: 0, y: 0}], heading: 0}, st: {type: none}, "
      "params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 0, tilt_e: 20}}\n";
  const std::string text =
      "cinefleet: 1\nmission: {id: t}\norigin: {lat: 54.17, lon: 10.13, alt: 0}\ndrones:\n"
      "  - {id: d1, home: {x: 0, y: -20}}\n  - {id: d2, home: {x: 5, y: -20}}\n"
      "events:\n  - {id: GO, expected_at: 30}\n  - {id: LATE, expected_at: 200}\n"
      "shots:\n  - {id: a, type: static, start: {event: GO}, drone: d1" +
      shot + "  - {id: b, type: static, start: {event: GO}, drone: d2" + shot +
      "  - {id: late, type: static, start: {event: LATE}" + shot;
  auto loaded = load_mission_text(text, "t.yaml");
  return *loaded.mission;
}

VehicleState flying(const std::string& id) {
  VehicleState s = landed(id);
  s.flight_state = FlightState::FlyingAuto;
  s.position = Vec3(0, 0, 10);
  s.battery = 0.9;
  return s;
}

TEST(Replanning, ALostDroneIsNoticedItsShotGoesToTheOtherAndItsPlanBecomesTheWayHome) {
  // Arrange: both drones flying their GO shots (action 2: take-off, go-to, shot).
  const Mission m = two_drones_and_a_late_shot();
  const auto plan = *planner::plan_mission(m, planner::PlannerSettings{});
  const std::string gone = plan.shot_drone.at("late");
  const std::string other = gone == "d1" ? "d2" : "d1";
  MissionController mc(m, plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  for (const std::string id : {"d1", "d2"}) {
    mc.on_drone_state(flying(id), 31.0);
    mc.on_scheduler_status(status(id, SchedulerState::Running, 2), 31.0, out);
  }
  // Act: `gone` falls silent after 31 s; `other` keeps reporting.
  out = {};
  mc.on_scheduler_status(status(other, SchedulerState::Running, 2), 32.4, out);
  mc.tick(32.4, out);
  EXPECT_TRUE(out.plans.empty());  // 1.4 s: not yet
  mc.on_scheduler_status(status(other, SchedulerState::Running, 2), 32.6, out);
  mc.tick(32.6, out);
  // Assert: lost, its shot interrupted, its plan the way home, "late" re-planned after `other`'s shot.
  ASSERT_GE(mc.contingencies().size(), 2u);
  EXPECT_EQ(mc.contingencies()[0].kind, "lost");
  EXPECT_EQ(mc.contingencies()[0].drone, gone);
  EXPECT_EQ(mc.contingencies()[0].message, "no scheduler status for 1.6 s (the last at t=31.0 s)");
  EXPECT_EQ(mc.contingencies()[1].kind, "re-planned");
  EXPECT_NE(mc.contingencies()[1].message.find("late -> " + other), std::string::npos) << mc.contingencies()[1].message;
  ASSERT_EQ(out.plans.size(), 2u);
  EXPECT_EQ(out.plans[0].drone_id, gone);
  ASSERT_EQ(out.plans[0].actions.size(), 2u);
  EXPECT_EQ(out.plans[0].actions[0].id, "go-to-home");
  EXPECT_EQ(out.plans[1].drone_id, other);
  EXPECT_GT(out.plans[1].revision, out.plans[0].revision);
  EXPECT_EQ(out.plans[1].actions[0].kind, ActionKind::GoTo);  // no take-off: it follows the running shot
  const auto log = mc.log();
  int interrupted = 0;
  for (const auto& a : log["actions"]) {
    if (a["drone"] == gone && a["id"] == (gone == "d1" ? "a" : "b")) {
      EXPECT_EQ(a["state"], "failed");
      EXPECT_EQ(a["reason"], "drone lost at t=32.6 s");
      ++interrupted;
    }
  }
  EXPECT_EQ(interrupted, 1);
  // ... and when its scheduler reports again, it is counted back in.
  out = {};
  mc.on_scheduler_status(status(gone, SchedulerState::Running, 0), 40.0, out);
  EXPECT_EQ(mc.contingencies()[2].kind, "rejoined");
  EXPECT_FALSE(mc.drones().at(gone).lost);
}

TEST(Replanning, WhenEveryDroneFallsSilentAtOnceTheGroundsLinkIsDownAndNoPlanChanges) {
  // Arrange: both drones flying their shots, last heard at 31.0 and 31.4 s (2 Hz statuses).
  const Mission m = two_drones_and_a_late_shot();
  const auto plan = *planner::plan_mission(m, planner::PlannerSettings{});
  MissionController mc(m, plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  mc.on_drone_state(flying("d1"), 31.0);
  mc.on_drone_state(flying("d2"), 31.0);
  mc.on_scheduler_status(status("d1", SchedulerState::Running, 2), 31.0, out);
  mc.on_scheduler_status(status("d2", SchedulerState::Running, 2), 31.4, out);
  // Act: 10 s of silence from both (ticks every 0.1 s), then both report again.
  out = {};
  for (double t = 31.1; t < 41.0; t += 0.1) mc.tick(t, out);
  const auto during = out;
  mc.on_scheduler_status(status("d1", SchedulerState::Running, 2), 41.0, out);
  mc.tick(41.1, out);
  for (double t = 41.2; t < 42.5; t += 0.1) mc.tick(t, out);  // d2's first status comes 1.4 s after d1's
  mc.on_scheduler_status(status("d2", SchedulerState::Running, 2), 42.4, out);
  mc.tick(42.5, out);
  // Assert: one "link-down" (once d2 too was silent), no drone lost (d2 had a full timeout from the
  // link's return), no plan sent; "link-up".
  EXPECT_TRUE(during.plans.empty());
  ASSERT_EQ(mc.contingencies().size(), 2u);
  EXPECT_EQ(mc.contingencies()[0].kind, "link-down");
  EXPECT_NEAR(mc.contingencies()[0].time, 32.95, 0.06);  // d2's 31.4 + 1.5 s
  EXPECT_EQ(mc.contingencies()[1].kind, "link-up");
  EXPECT_EQ(mc.contingencies()[1].message, "drones heard again after 9.7 s of silence");  // 31.4 to 41.1 s
  EXPECT_FALSE(mc.drones().at("d1").lost);
  EXPECT_FALSE(mc.drones().at("d2").lost);
  EXPECT_TRUE(out.plans.empty());
}

// d1 and d2 flying the plan of t=0: take-off and go-to done, their GO shot (action 2) running; GO at 30 s.
struct UnderWay {
  Mission m = two_drones_and_a_late_shot();
  planner::MissionPlan plan = *planner::plan_mission(m, planner::PlannerSettings{});
  void report_progress(MissionController& mc, double now, ControllerOutputs& out) const {
    for (const auto& p : plan.plans) {
      mc.on_drone_state(flying(p.drone_id), now);
      for (const auto& a : p.actions) {
        const ActionState st = a.index < 2    ? ActionState::Done
                               : a.index == 2 ? ActionState::Running
                                              : ActionState::Pending;
        mc.on_action_status({p.drone_id, a.index, a.id, a.kind, st, a.index < 3 ? 1.0 : -1.0, -1, -1, 0, ""}, now, out);
      }
    }
  }
  [[nodiscard]] SchedulerReport flying_status(const std::string& id) const {
    SchedulerReport r = status(id, SchedulerState::Running, 2);
    r.started_at = -1.5;
    r.events = {{"GO", 30.0, EventSource::Scheduled}};
    return r;
  }
};

TEST(Recovery, ARestartedControllerTakesTheMissionUpFromTheDronesAndSendsNoPlan) {
  // Arrange: a controller started at t=50 s hears both drones' flown plans, statuses and progress.
  UnderWay w;
  MissionController mc(w.m, w.plan, scheduled_run());
  mc.begin_recovery(50.0, 2.0);
  ControllerOutputs out;
  for (const auto& p : w.plan.plans) mc.on_flown_plan(p, 50.1);
  mc.on_scheduler_status(w.flying_status("d1"), 50.2, out);
  mc.tick(50.2, out);
  const bool waited_for_d2 = mc.recovering();
  mc.on_scheduler_status(w.flying_status("d2"), 50.3, out);
  w.report_progress(mc, 50.3, out);
  // Act
  mc.tick(50.4, out);
  // Assert: running, no plan sent, GO sent again with its first time, nobody lost or re-planned.
  EXPECT_TRUE(waited_for_d2);
  EXPECT_FALSE(mc.recovering());
  EXPECT_EQ(mc.state(), MissionState::Running);
  EXPECT_TRUE(out.plans.empty());
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].id, "GO");
  EXPECT_DOUBLE_EQ(out.events[0].time, 30.0);
  ASSERT_EQ(mc.contingencies().size(), 1u);
  EXPECT_EQ(mc.contingencies()[0].kind, "ground-restarted");
  const std::string d1 = "d1 at action 2 of " + std::to_string(w.plan.plans[0].actions.size()) + " (revision 1)";
  EXPECT_NE(mc.contingencies()[0].message.find(d1), std::string::npos) << mc.contingencies()[0].message;
  EXPECT_NE(mc.contingencies()[0].message.find("events GO (t=30.0)"), std::string::npos);
  EXPECT_EQ(mc.actions_done("d1"), 2u);
  EXPECT_EQ(mc.actions_total("d1"), w.plan.plans[0].actions.size());
  // ... GO is not raised again, LATE is at its time.
  out = {};
  mc.request_event({"GO", 60.0, EventSource::Manual}, "cli", 60.0, out);
  mc.tick(200.0, out);
  ASSERT_EQ(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].id, "LATE");
  EXPECT_NE(out.notices.at(0).find("already raised at t=30.0"), std::string::npos);
}

TEST(Recovery, WhenNoDroneFliesAPlanYetTheRestartedControllerSendsThePlans) {
  UnderWay w;
  MissionController mc(w.m, w.plan, ControllerSettings{});
  mc.begin_recovery(5.0, 2.0);
  ControllerOutputs out;
  for (const std::string id : {"d1", "d2"}) mc.on_scheduler_status(status(id, SchedulerState::Idle, -1, 0), 5.2, out);
  mc.tick(5.3, out);
  ASSERT_EQ(out.plans.size(), 2u);
  EXPECT_DOUBLE_EQ(out.plans[0].stamp, 5.3);
  EXPECT_EQ(mc.state(), MissionState::Running);
  EXPECT_EQ(mc.contingencies().at(0).message, "no drone flies a plan yet: the plans were sent");
}

TEST(Recovery, ADroneWhosePlanHasNotComeIsWaitedForUntilTheWindowCloses) {
  // Arrange: d1 reports revision 1 but its flown plan never arrives; d2's does.
  UnderWay w;
  MissionController mc(w.m, w.plan, ControllerSettings{});
  mc.begin_recovery(50.0, 2.0);
  ControllerOutputs out;
  mc.on_flown_plan(w.plan.plans[1], 50.1);
  for (const std::string id : {"d1", "d2"}) {
    mc.on_drone_state(flying(id), 50.2);
    mc.on_scheduler_status(w.flying_status(id), 50.2, out);
  }
  // Act
  mc.tick(51.9, out);
  const bool still = mc.recovering();
  mc.tick(52.0, out);
  // Assert: taken up at the window's end; d1, with no known plan, is given what is left.
  EXPECT_TRUE(still);
  EXPECT_FALSE(mc.recovering());
  const auto sent =
      std::find_if(out.plans.begin(), out.plans.end(), [](const DronePlan& p) { return p.drone_id == "d1"; });
  ASSERT_NE(sent, out.plans.end());
  EXPECT_DOUBLE_EQ(sent->stamp, 52.0);
  EXPECT_EQ(sent->actions.front().kind, ActionKind::GoTo);  // it is flying: no take-off
}

TEST(SchedulerRestart, MidShotItsShotIsReportedInterruptedAndItIsGivenWhatIsLeft) {
  // Arrange: the mission under way since t=0.
  UnderWay w;
  MissionController mc(w.m, w.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  for (const std::string id : {"d1", "d2"}) mc.on_scheduler_status(w.flying_status(id), 31.0, out);
  w.report_progress(mc, 31.0, out);
  // Act: d1's scheduler reports from a process started at t=40 s, flying nothing.
  out = {};
  SchedulerReport fresh = status("d1", SchedulerState::Idle, -1, 0);
  fresh.started_at = 40.0;
  mc.on_scheduler_status(fresh, 40.5, out);
  mc.on_scheduler_status(w.flying_status("d2"), 40.5, out);
  mc.tick(40.6, out);
  // Assert: its shot "a" failed with the reason, and it got a plan sent after its start.
  ASSERT_GE(mc.contingencies().size(), 2u);
  EXPECT_EQ(mc.contingencies()[0].kind, "restarted");
  EXPECT_EQ(mc.contingencies()[0].message,
            "its scheduler restarted at t=40.0 s mid-mission (a interrupted): what is left is planned again");
  EXPECT_EQ(mc.contingencies()[1].kind, "re-planned");
  const auto sent =
      std::find_if(out.plans.begin(), out.plans.end(), [](const DronePlan& p) { return p.drone_id == "d1"; });
  ASSERT_NE(sent, out.plans.end());
  EXPECT_GT(sent->stamp, 40.0);
  EXPECT_EQ(sent->actions.front().kind, ActionKind::GoTo);
  bool reported = false;
  const auto log = mc.log();
  for (const auto& a : log["actions"]) {
    if (a["drone"] == "d1" && a["id"] == "a") {
      EXPECT_EQ(a["state"], "failed");
      EXPECT_EQ(a["reason"], "interrupted: d1's scheduler restarted at t=40.0 s");
      reported = true;
    }
  }
  EXPECT_TRUE(reported) << log["actions"].dump();
  // ... and only once: its next statuses (same start) change nothing.
  out = {};
  mc.on_scheduler_status(fresh, 41.0, out);
  mc.tick(41.1, out);
  EXPECT_TRUE(out.plans.empty());
}

TEST(SchedulerRestart, AStackThatStartedAfterItsPlanWasSentGetsItAgain) {
  UnderWay w;
  MissionController mc(w.m, w.plan, ControllerSettings{});
  ControllerOutputs out;
  mc.start(0.0, out);
  out = {};
  SchedulerReport late = status("d2", SchedulerState::Idle, -1, 0);
  late.started_at = 3.0;
  mc.on_scheduler_status(late, 3.5, out);
  ASSERT_EQ(out.plans.size(), 1u);
  EXPECT_EQ(out.plans[0].drone_id, "d2");
  EXPECT_EQ(out.plans[0].revision, w.plan.plans[1].revision);
  EXPECT_EQ(out.plans[0].actions.size(), w.plan.plans[1].actions.size());
  EXPECT_DOUBLE_EQ(out.plans[0].stamp, 3.5);
  EXPECT_EQ(mc.contingencies().at(0).message,
            "its scheduler started at t=3.0 s, after its plan: revision 1 sent again");
}

// Both drones flying their GO shot (action 2) at t=31, each one's shot reported running.
struct BothShooting {
  Mission mission = two_drones_and_a_late_shot();
  planner::MissionPlan plan = *planner::plan_mission(mission, planner::PlannerSettings{});
  MissionController mc{mission, plan, ControllerSettings{}};
  ControllerOutputs out;
  BothShooting() {
    mc.start(0.0, out);
    for (const std::string id : {"d1", "d2"}) {
      mc.on_drone_state(flying(id), 31.0);
      mc.on_scheduler_status(status(id, SchedulerState::Running, 2), 31.0, out);
      mc.on_action_status({id, 2, id == "d1" ? "a" : "b", ActionKind::Shoot, ActionState::Running, 30, -1, 30, 0, ""},
                          31.0, out);
    }
    out = {};
  }
};

TEST(TakeOut, ADroneTakenOutFinishesItsShotThenGoesHomeAndItsShotLeftGoesToTheOther) {
  // Arrange
  BothShooting f;
  const std::string out_drone = f.plan.shot_drone.at("late");
  const std::string other = out_drone == "d1" ? "d2" : "d1";
  // Act
  const std::string done = f.mc.take_out_drone(out_drone, "dashboard 10.0.0.7 page Q", 32.0, f.out);
  const std::string again = f.mc.take_out_drone(out_drone, "dashboard 10.0.0.7 page Q", 33.0, f.out);
  // Assert: "late" re-planned on the other; the one taken out gets its way home after its running shot.
  EXPECT_EQ(done, "");
  EXPECT_EQ(again, out_drone + " was taken out already");
  ASSERT_GE(f.mc.contingencies().size(), 2u);
  EXPECT_EQ(f.mc.contingencies()[0].kind, "taken-out");
  EXPECT_EQ(f.mc.contingencies()[0].drone, out_drone);
  EXPECT_NE(f.mc.contingencies()[0].message.find("by dashboard 10.0.0.7 page Q"), std::string::npos);
  EXPECT_NE(f.mc.contingencies()[1].message.find("late -> " + other), std::string::npos)
      << f.mc.contingencies()[1].message;
  const DronePlan* home = nullptr;
  const DronePlan* more = nullptr;
  for (const auto& p : f.out.plans) (p.drone_id == out_drone ? home : more) = &p;
  ASSERT_NE(home, nullptr);
  ASSERT_NE(more, nullptr);
  ASSERT_FALSE(home->actions.empty());
  EXPECT_EQ(home->actions.front().id, "go-to-home");  // no take-off: it follows the shot it runs
  EXPECT_TRUE(std::any_of(more->actions.begin(), more->actions.end(), [](const auto& a) { return a.id == "late"; }));
  const auto log = f.mc.log();
  int still_running = 0;  // ... which it keeps: its record is not replaced
  for (const auto& a : log["actions"])
    if (a["drone"] == out_drone && a["index"] == 2 && a["state"] == "running") ++still_running;
  EXPECT_EQ(still_running, 1) << log["actions"].dump(1);
  ASSERT_EQ(log["taken_out"].size(), 1u);
  EXPECT_EQ(log["taken_out"][0]["kind"], "drone");
  EXPECT_EQ(log["taken_out"][0]["id"], out_drone);
}

TEST(TakeOut, AShotTakenOutIsDroppedFromWhatIsLeftNotWhileItRunsAndIsNoFailure) {
  // Arrange
  BothShooting f;
  const std::string had_late = f.plan.shot_drone.at("late");
  // Act
  const std::string running = f.mc.take_out_shot("a", "director", 32.0, f.out);
  const std::string unknown = f.mc.take_out_shot("zzz", "director", 32.0, f.out);
  const std::string done = f.mc.take_out_shot("late", "director", 32.0, f.out);
  // Assert: "a" is flown to its end; "late" is in no plan now: its drone was given its way home.
  EXPECT_EQ(running,
            "a is running on d1: its drone flies it to its end (take the drone out, or raise its alarm, to "
            "stop it)");
  EXPECT_EQ(unknown, "the mission has no shot 'zzz'");
  EXPECT_EQ(done, "");
  for (const auto& p : f.out.plans) {
    for (const auto& a : p.actions) EXPECT_NE(a.id, "late") << p.drone_id;
  }
  EXPECT_TRUE(
      std::any_of(f.out.plans.begin(), f.out.plans.end(), [&](const DronePlan& p) { return p.drone_id == had_late; }));
  // ... and once both GO shots are done and both drones landed, the mission is completed, not failed.
  for (const std::string id : {"d1", "d2"}) {
    f.mc.on_action_status({id, 2, id == "d1" ? "a" : "b", ActionKind::Shoot, ActionState::Done, 30, 40, 30, 0, ""},
                          41.0, f.out);
    f.mc.on_scheduler_status(status(id, SchedulerState::Completed, -1, 9), 60.0, f.out);
    f.mc.on_drone_state(landed(id), 60.0);
  }
  f.mc.tick(60.0, f.out);
  EXPECT_EQ(f.mc.state(), MissionState::Completed) << f.mc.message();
  EXPECT_NE(f.mc.message().find("2/2 shots done"), std::string::npos) << f.mc.message();
  EXPECT_NE(f.mc.message().find("1 taken out by the director"), std::string::npos) << f.mc.message();
}

}  // namespace
}  // namespace cf::mission_controller
