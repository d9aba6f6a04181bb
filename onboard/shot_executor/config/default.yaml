# cinefleet-shot-executor: drone and gimbal control for the actions the scheduler orders.
shot_executor:
  control_rate: 50            # Hz of drone and gimbal control (mission time)
  rt_smoothing_bandwidth: 2.5      # rad/s: smoother of an RT that follows a real target (its lag round a bend
                                   # is about 2 dv / bandwidth, dv the estimate's velocity lag)
  arrival_radius: 0.6         # m, go-to waypoint reached
  arrival_speed: 0.6          # m/s, and nearly stopped
  corner_radius: 2.0          # m: a go-to corner (round a no-fly zone) is flown through this close ...
  corner_max_turn_deg: 100    # ... if the path turns there by less than this; a sharper turn stops there
  takeoff_tolerance: 0.5      # m
  navigation_timeout_margin: 30.0
  takeoff_refusals: 3         # a take-off the vehicle (or its autopilot) refuses this often fails, with its reason
  takeoff_arming_timeout: 150 # s a take-off may wait on the ground for the vehicle to arm (its autopilot getting ready)
  camera_iso: 100
  camera_white_balance: auto  # auto, daylight, cloudy, tungsten or fluorescent
  manual_gimbal_timeout: 1.0  # s (wall time) without the director's word while the gimbal is held by hand: the shot takes it back
  target_hold_time: 3.0       # s a shot keeps the last good estimate of a lost target, then stops
  target_lookahead: 4.0       # s: a shot on a target waits where the target will be this far on (and its run-up's half)
  vision:                     # a real ST whose source is visual or gps+visual
    enabled: true             # false: GPS points the camera even when the target is seen (to compare)
    timeout: 1.0              # s without a fresh image (detector behind or stopped): back to GPS
    gate_deg: 8.0             # a blob this far from the GPS estimate's direction is not the ST
    min_confidence: 0.5
  avoidance:
    warning_timeout: 0.3      # s an enforced conflict warning counts without a newer one
    preferred_velocity_rate: 20  # Hz (mission time) the wanted velocity goes to the avoidance
  tracking:
    kp: 1.5
    kp_z: 1.5
    max_speed: 6.0
    max_vertical_speed: 2.5
    max_acceleration: 4.0
    kp_yaw: 1.5
    max_yaw_rate: 1.0
  gimbal:
    kp: 6.0
    ki: 9.0
    integral_limit: 0.1
    max_rate: 2.5
    shaping_step_deg: 20.0    # a turn larger than this follows a level pan/tilt path (no roll lock at the nadir)
