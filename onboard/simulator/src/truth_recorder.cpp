#include "cf/simulator/truth_recorder.hpp"

namespace cf::sim {

TruthRecorder::TruthRecorder(const std::string& dir, const std::string& drones_file, bool targets) {
  if (dir.empty()) return;
  if (!drones_file.empty()) drones_.open(dir + "/" + drones_file);
  if (targets) targets_.open(dir + "/truth_targets.csv");
  if (drones_.is_open())
    drones_
        << "t,drone,x,y,z,vx,vy,vz,ax,ay,az,yaw,battery,flight_state,cam_qw,cam_qx,cam_qy,cam_qz,gimbal_wx,gimbal_wy,"
           "gimbal_wz,recording\n";
  if (targets_.is_open()) targets_ << "t,target,x,y,z,vx,vy,vz\n";
  drones_.precision(10);
  targets_.precision(10);
}

void TruthRecorder::record(double now, SimWorld& world) {
  for (auto& d : world.drones()) {
    if (!drones_.is_open()) break;
    const auto& m = d->model;
    const Quat cam(d->gimbal.camera());
    const Vec3& w = d->gimbal.rate();
    drones_ << now << ',' << d->id << ',' << m.position().x() << ',' << m.position().y() << ',' << m.position().z()
            << ',' << m.velocity().x() << ',' << m.velocity().y() << ',' << m.velocity().z() << ','
            << m.acceleration().x() << ',' << m.acceleration().y() << ',' << m.acceleration().z() << ',' << m.yaw()
            << ',' << m.battery() << ',' << to_string(d->autopilot.flight_state()) << ',' << cam.w() << ',' << cam.x()
            << ',' << cam.y() << ',' << cam.z() << ',' << w.x() << ',' << w.y() << ',' << w.z() << ','
            << (d->camera.recording ? 1 : 0) << '\n';
  }
  if (!targets_.is_open()) return;
  for (const auto& t : world.targets()) {
    const Vec3 p = t.position(now);
    const Vec3 v = t.velocity(now);
    targets_ << now << ',' << t.spec().id << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << v.x() << ','
             << v.y() << ',' << v.z() << '\n';
  }
}

void TruthRecorder::flush() {
  if (drones_.is_open()) drones_.flush();
  if (targets_.is_open()) targets_.flush();
}

}  // namespace cf::sim
