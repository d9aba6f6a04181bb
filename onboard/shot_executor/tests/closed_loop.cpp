#include "closed_loop.hpp"

#include <cmath>

#include "cf/common/shots/camera_model.hpp"
#include "cf/common/shots/shot_geometry.hpp"

namespace cf::executor::test {

void LoopVehicle::step(const ExecutorOutputs& out, double dt) {
  if (out.velocity) {
    Vec3 a = (out.velocity->velocity - state.velocity) / 0.3;
    if (a.norm() > 4.0) a *= 4.0 / a.norm();
    state.velocity += a * dt;
    state.yaw = wrap_angle(state.yaw + out.velocity->yaw_rate * dt);
  }
  state.position += state.velocity * dt;
  if (out.gimbal_rate && out.gimbal_rate->norm() > 1e-12) {
    camera = Eigen::AngleAxisd(out.gimbal_rate->norm() * dt, out.gimbal_rate->normalized()).toRotationMatrix() * camera;
  }
}

ShotRun fly(const ShotSpec& shot, const Vec3& start_position, double run_up,
            const std::function<std::optional<Vec3>(double)>& taken_over) {
  ExecutorSettings settings;
  ShotExecutor exec(settings);
  LoopVehicle veh;
  veh.state.position = start_position;
  veh.state.flight_state = FlightState::FlyingAuto;
  PlannedAction action;
  action.kind = ActionKind::Shoot;
  action.shot = shot;
  action.run_up = run_up;
  const double dt = 0.02;
  const double start = 1.0 + run_up;
  ExecutorOutputs out;
  const TargetTracks no_targets;
  Inputs in{veh.state, veh.camera, no_targets, false, true};
  exec.on_order({1, ExecutorOrderKind::PrepareShot, action, 0}, in, 0.0, out);
  const ShotGeometry geometry(shot);
  const VirtualTrajectory rt(shot);
  double sq = 0, psq = 0, worst = 0, whole_sq = 0;
  int n = 0, whole = 0;
  for (double t = 0; t < start + shot.duration; t += dt) {
    if (std::abs(t - 0.5) < dt / 2) exec.on_order({2, ExecutorOrderKind::StartShot, action, start}, in, t, out);
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    const auto avoiding = taken_over ? taken_over(t - start) : std::nullopt;
    if (avoiding) out.velocity = VelocityCommand{*avoiding, 0.0, std::nullopt};
    veh.step(out, dt);
    const double tau = t + dt - start;
    const RtFrame f = rt.frame_at(tau);
    const ShotReference ideal = geometry.reference(f, rt.frame_at(0), tau, f.origin);
    if (tau >= 0.0) {
      worst = std::max(worst, (veh.state.position - ideal.position).norm());
      whole_sq += (veh.state.position - ideal.position).squaredNorm();
      ++whole;
    }
    if (tau > 2.0) {  // after the settling time, against the ideal reference (exact rail frame)
      sq += (veh.state.position - ideal.position).squaredNorm();
      const Vec3 axis = veh.camera.col(0);
      const Vec3 los = shot.st_type == StType::None ? ideal.camera_direction : Vec3(f.origin - veh.state.position);
      psq += std::pow(rad2deg(angle_between(axis, los)), 2);
      ++n;
    }
  }
  return {std::sqrt(sq / n), std::sqrt(psq / n), 0, worst, std::sqrt(whole_sq / std::max(whole, 1))};
}

}  // namespace cf::executor::test
