#include "host_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/test/support.hpp"
#include "run_settings.hpp"

namespace cf::cli {
namespace {

Mission parkour() {
  auto load = load_mission_file(test::source("missions/parkour.yaml"));
  EXPECT_TRUE(load.mission.has_value());
  return *load.mission;
}

std::vector<std::string> names_in(const ProcessLaunch& p) {
  std::vector<std::string> out;
  for (const auto& c : p.components) out.push_back(c.name);
  return out;
}

const LaunchPaths kPaths{"/m.yaml", "/out", false, false, false};

TEST(ProcessLayout, ProcessesLayoutGivesEveryComponentItsOwnProcess) {
  // Arrange: parkour, 2 drones: simulator, controller, and 5 on board each.
  const auto components = host_components(parkour(), kAllHosts, kPaths);
  ASSERT_TRUE(components);
  // Act
  const auto processes = group_into_processes(*components, Layout::Processes, {});
  // Assert
  ASSERT_EQ(processes.size(), components->size());
  EXPECT_EQ(processes.size(), 12u);
  for (const auto& p : processes) {
    ASSERT_EQ(p.components.size(), 1u);
    EXPECT_EQ(p.name, p.components[0].name);
  }
}

TEST(ProcessLayout, PerDroneGivesEachStackAndTheGroundAProcessAndKeepsApartWhatIsAskedFor) {
  // Arrange: parkour with a simulator per drone, as cinefleet run composes it.
  const auto components = host_components(parkour(), kAllHosts, {"/m.yaml", "/out", false, false, true});
  ASSERT_TRUE(components);
  // Act
  const auto processes = group_into_processes(*components, Layout::PerDrone, {"shot-executor"});
  // Assert: the ground with the targets' devices; each drone with its hardware; the executors apart.
  ASSERT_EQ(processes.size(), 5u);
  EXPECT_EQ(processes[0].name, "ground");
  EXPECT_EQ(names_in(processes[0]), (std::vector<std::string>{"simulator-ground", "mission-controller"}));
  EXPECT_EQ(processes[1].name, "drone1");
  EXPECT_EQ(names_in(processes[1]), (std::vector<std::string>{"simulator-drone1", "ual-drone1", "target-tracker-drone1",
                                                              "scheduler-drone1", "collision-avoidance-drone1"}));
  EXPECT_EQ(processes[2].name, "drone2");
  EXPECT_EQ(processes[3].name, "shot-executor-drone1");
  EXPECT_EQ(processes[4].name, "shot-executor-drone2");
  EXPECT_TRUE(processes[0].ends_the_run_when_it_dies());
  EXPECT_FALSE(processes[1].ends_the_run_when_it_dies());  // a drone may be lost: the mission goes on
  EXPECT_FALSE(processes[3].ends_the_run_when_it_dies());
}

TEST(ProcessLayout, AProcessOfOneComponentIsThatComponents) {
  // Arrange: one whole-fleet simulator (no simulator per drone)
  const auto components = host_components(parkour(), kAllHosts, kPaths);
  ASSERT_TRUE(components);
  // Act
  const auto processes = group_into_processes(*components, Layout::PerDrone, {"simulator"});
  // Assert: kept apart, the simulator runs alone, under its own name (its log: logs/simulator.log).
  ASSERT_EQ(processes.size(), 4u);
  EXPECT_EQ(processes[0].name, "simulator");
  EXPECT_EQ(processes[1].name, "mission-controller");
  EXPECT_EQ(processes[2].name, "drone1");
}

TEST(ProcessLayout, SingleHostsEverythingButTheDiscoveryServer) {
  const auto components = host_components(parkour(), kAllHosts, {"/m.yaml", "/out", false, true, false});
  ASSERT_TRUE(components);
  const auto processes = group_into_processes(*components, Layout::Single, {});
  ASSERT_EQ(processes.size(), 2u);
  EXPECT_EQ(processes[0].name, "discovery-server");
  EXPECT_EQ(processes[1].name, "cinefleet");
  EXPECT_EQ(processes[1].components.size(), components->size() - 1);
}

// The thread each of `p`'s components runs on, by component name ("" = one of its own).
std::map<std::string, std::string> threads_of(const ProcessLaunch& p) {
  std::map<std::string, std::string> out;
  for (const auto& c : p.components) out[c.name] = c.thread;
  return out;
}

TEST(ProcessLayout, ADronesControlChainSharesAThreadAndAPreviewsSimulatorKeepsItsOwn) {
  // Arrange: parkour (GPS targets: no camera images), a simulator per drone as the composed layouts run.
  const auto components = host_components(parkour(), kAllHosts, {"/m.yaml", "/out", false, false, true});
  ASSERT_TRUE(components);
  // Act
  const auto per_drone = group_into_processes(*components, Layout::PerDrone, {});
  const auto single = group_into_processes(*components, Layout::Single, {});
  // Assert: on a drone's process its hardware and its stack share the drone's thread; the ground's
  // components have their own; in a preview (single) the simulators keep theirs, the stacks share.
  ASSERT_EQ(per_drone.size(), 3u);
  const auto drone1 = threads_of(per_drone[1]);
  for (const auto& name : {"simulator-drone1", "ual-drone1", "target-tracker-drone1", "shot-executor-drone1",
                           "scheduler-drone1", "collision-avoidance-drone1"}) {
    EXPECT_EQ(drone1.at(name), "drone1") << name;
  }
  EXPECT_EQ(threads_of(per_drone[0]).at("mission-controller"), "");
  ASSERT_EQ(single.size(), 1u);
  const auto all = threads_of(single[0]);
  EXPECT_EQ(all.at("simulator-drone1"), "");
  EXPECT_EQ(all.at("simulator-drone2"), "");
  EXPECT_EQ(all.at("shot-executor-drone2"), "drone2");
}

TEST(ProcessLayout, OnADroneHostTheSimulatorOfItsHardwareJoinsItsStack) {
  const auto components = host_components(parkour(), "drone2", kPaths);
  ASSERT_TRUE(components);
  const auto processes = group_into_processes(*components, Layout::PerDrone, {});
  ASSERT_EQ(processes.size(), 1u);
  EXPECT_EQ(processes[0].name, "drone2");
  EXPECT_EQ(processes[0].components.front().name, "simulator-drone2");
  EXPECT_FALSE(processes[0].ends_the_run_when_it_dies());
}

TEST(ProcessLayout, LayoutNamesAreCheckedWithTheChoicesInTheError) {
  EXPECT_TRUE(parse_layout("per-drone"));
  const auto bad = parse_layout("per_drone");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "layout 'per_drone': expected processes, per-drone or single");
}

TEST(RunSettings, LaunchSettingsAreTheRunsOwnAndOnlyLayoutAndApart) {
  const Mission m = parkour();
  const auto ok = route_settings(m, {"launch.layout=per-drone", "launch.apart=[shot-executor]"});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->launch.at("layout"), "per-drone");
  EXPECT_EQ(ok->launch.at("apart"), "[shot-executor]");
  EXPECT_TRUE(ok->by_component.empty());
  const auto drone = route_settings(m, {"drone1:launch.layout=single"});
  ASSERT_FALSE(drone);
  EXPECT_NE(drone.error().message.find("launch settings are the host's"), std::string::npos);
  const auto unknown = route_settings(m, {"launch.speed=4"});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("launch has layout and apart, not 'speed'"), std::string::npos);
}

TEST(RunSettings, TheMavlinkBackendGetsEachDronesAutopilotOnAPortOfTheDomain) {
  // Arrange
  const Mission m = parkour();
  auto plain = route_settings(m, {});
  auto mavlink = route_settings(m, {"ual.backend=mavlink", "drone2:ual.mavlink.url=udpout://10.0.0.2:14550"});
  ASSERT_TRUE(plain);
  ASSERT_TRUE(mavlink);
  // Act
  ASSERT_TRUE(serve_autopilots_over_mavlink(m, 7, *plain));
  ASSERT_TRUE(serve_autopilots_over_mavlink(m, 7, *mavlink));
  // Assert: the simulator backend untouched; with MAVLink, drone i on 20000 + 50 * 7 + i, drone2's own
  // URL kept (the last --set of a key wins: it comes after).
  EXPECT_TRUE(plain->arguments("simulator", "").empty());
  const auto sim = mavlink->arguments("simulator", "");
  EXPECT_NE(std::find(sim.begin(), sim.end(), "simulator.mavlink.enabled=true"), sim.end());
  EXPECT_NE(std::find(sim.begin(), sim.end(), "simulator.mavlink.base_port=20350"), sim.end());
  const auto d1 = mavlink->arguments("ual", "drone1");
  EXPECT_NE(std::find(d1.begin(), d1.end(), "ual.mavlink.url=udpout://127.0.0.1:20350"), d1.end());
  const auto d2 = mavlink->arguments("ual", "drone2");
  ASSERT_FALSE(d2.empty());
  EXPECT_EQ(d2.back(), "ual.mavlink.url=udpout://10.0.0.2:14550");
  EXPECT_EQ(std::count(d2.begin(), d2.end(), "ual.mavlink.url=udpout://127.0.0.1:20351"), 0);
}

}  // namespace
}  // namespace cf::cli
