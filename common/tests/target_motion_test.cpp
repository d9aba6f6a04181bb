#include "cf/common/shots/target_motion.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cf/common/mission/mission_loader.hpp"

namespace cf {
namespace {

// A file in a directory of its own, removed with it.
class ScratchDir {
 public:
  ScratchDir()
      : path_(std::filesystem::temp_directory_path() /
              ("cf-track-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return (path_ / name).string();
  }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(TargetMotion, FollowsARecordedTrackLinearlyBetweenRowsAndStopsAtItsEnd) {
  TargetSpec spec;
  spec.track = {{0.0, Vec3(0, 0, 0)}, {10.0, Vec3(30, 0, 0)}, {20.0, Vec3(30, 40, 0)}};
  const TargetMotion motion(spec);
  EXPECT_NEAR((motion.position(5.0) - Vec3(15, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((motion.position(15.0) - Vec3(30, 20, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((motion.position(99.0) - Vec3(30, 40, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((motion.velocity(12.0) - Vec3(0, 4, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(motion.velocity(25.0).norm(), 0.0, 1e-12);
  EXPECT_NEAR(motion.mean_speed(), 70.0 / 20.0, 1e-12);  // 30 + 40 m in 20 s
  EXPECT_EQ(motion.path_from(5.0).size(), 3u);           // here, then the two rows still ahead
}

TEST(TargetMotion, FollowsARouteAtItsSpeed) {
  TargetSpec spec;
  spec.route = {Vec3(0, 0, 0), Vec3(100, 0, 0)};
  spec.speed = 2.0;
  const TargetMotion motion(spec);
  EXPECT_NEAR(motion.position(10.0).x(), 20.0, 1e-12);
  EXPECT_NEAR(motion.velocity(10.0).x(), 2.0, 1e-12);
  EXPECT_NEAR(motion.position(-3.0).x(), 0.0, 1e-12);
}

TEST(TrackCsv, ReadsAHeaderCommentsAndTimesFromTheFirstRow) {
  const ScratchDir dir;
  const std::string path = dir.write("log.csv",
                                     "time,lat,lon,alt\n"
                                     "# a GPS logger's export\n"
                                     "1000.0,54.1985,10.1242,25\n"
                                     "1002.5,54.1985,10.1246,25  # 0.0004 deg of longitude east\n");
  const LocalFrame frame({54.1985, 10.1242, 25});
  Diagnostics diags;
  const auto track = read_track_csv(path, frame, "targets[0].sim.track", diags);
  ASSERT_TRUE(diags.empty()) << diags.front().str();
  ASSERT_EQ(track.size(), 2u);
  EXPECT_DOUBLE_EQ(track[1].t, 2.5);
  EXPECT_NEAR(track[1].position.x(), 26.1, 0.1);  // 0.0004 deg * 111.3 km * cos(54.2 deg)
  EXPECT_NEAR(track[1].position.y(), 0.0, 0.01);
}

TEST(TrackCsv, ABadRowIsReportedWithTheCsvFileAndItsLine) {
  const ScratchDir dir;
  const std::string path = dir.write("log.csv", "time,lat,lon,alt\n0,54.1,10.1,0\n1,54.1,banana,0\n");
  Diagnostics diags;
  EXPECT_TRUE(read_track_csv(path, LocalFrame({54.1, 10.1, 0}), "targets[0].sim.track", diags).empty());
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags[0].file, path);
  EXPECT_EQ(diags[0].line, 3);
  EXPECT_EQ(diags[0].path, "targets[0].sim.track");
  EXPECT_NE(diags[0].message.find("four numbers"), std::string::npos);
}

TEST(TrackCsv, TimesMustIncrease) {
  const ScratchDir dir;
  const std::string path = dir.write("log.csv", "0,54.1,10.1,0\n5,54.1,10.1,0\n5,54.1,10.1,0\n");
  Diagnostics diags;
  read_track_csv(path, LocalFrame({54.1, 10.1, 0}), "k", diags);
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags[0].line, 3);
  EXPECT_NE(diags[0].message.find("times must increase"), std::string::npos);
}

TEST(TrackCsv, AMissionLoadsItsTargetsTrackRelativeToItself) {
  const ScratchDir dir;
  dir.write("boat.csv", "0,54.17,10.13,0\n10,54.17,10.1305,0\n");
  const std::string mission = dir.write("m.yaml", R"(cinefleet: 1
mission: {id: rehearsal}
origin: {lat: 54.17, lon: 10.13, alt: 0}
drones:
  - {id: d1, home: {x: 0, y: -20}}
targets:
  - {id: boat, sim: {track: boat.csv, start: {event: GO}}}
events:
  - {id: GO, expected_at: 10}
shots:
  - {id: s, type: lateral, start: {event: GO}, duration: 10, rt: {mode: actual-target, target: boat},
     st: {type: real, target: boat}, params: {y_0: -10, z_0: 3}}
)");
  const auto load = load_mission_file(mission);
  ASSERT_TRUE(load.mission.has_value()) << (load.diagnostics.empty() ? "" : load.diagnostics.front().str());
  const TargetSpec& boat = load.mission->targets.front();
  ASSERT_EQ(boat.track.size(), 2u);
  EXPECT_NEAR(boat.track[1].position.x(), 32.6, 0.2);  // 0.0005 deg of longitude at 54.17 deg
}

}  // namespace
}  // namespace cf
