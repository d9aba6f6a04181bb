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

TruthRows truth_rows(double now, SimWorld& world, bool targets) {
  TruthRows rows;
  rows.time = now;
  for (auto& d : world.drones()) {
    const auto& m = d->model;
    rows.drones.push_back({d->id, m.position(), m.velocity(), m.acceleration(), m.yaw(), m.battery(),
                           d->autopilot.flight_state(), Quat(d->gimbal.camera()), d->gimbal.rate(),
                           d->camera.recording});
  }
  if (!targets) return rows;
  for (const auto& t : world.targets()) rows.targets.push_back({t.spec().id, t.position(now), t.velocity(now)});
  return rows;
}

void TruthRecorder::record(const TruthRows& rows) {
  const double now = rows.time;
  for (const auto& d : rows.drones) {
    if (!drones_.is_open()) break;
    const Vec3& p = d.position;
    const Vec3& v = d.velocity;
    const Vec3& a = d.acceleration;
    const Quat& cam = d.camera;
    const Vec3& w = d.gimbal_rate;
    drones_ << now << ',' << d.id << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << v.x() << ',' << v.y() << ','
            << v.z() << ',' << a.x() << ',' << a.y() << ',' << a.z() << ',' << d.yaw << ',' << d.battery << ','
            << to_string(d.flight_state) << ',' << cam.w() << ',' << cam.x() << ',' << cam.y() << ',' << cam.z() << ','
            << w.x() << ',' << w.y() << ',' << w.z() << ',' << (d.recording ? 1 : 0) << '\n';
  }
  if (!targets_.is_open()) return;
  for (const auto& t : rows.targets) {
    const Vec3& p = t.position;
    const Vec3& v = t.velocity;
    targets_ << now << ',' << t.id << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << v.x() << ',' << v.y()
             << ',' << v.z() << '\n';
  }
}

void TruthRecorder::flush() {
  if (drones_.is_open()) drones_.flush();
  if (targets_.is_open()) targets_.flush();
}

}  // namespace cf::sim
