# cinefleet-ual: the vehicle abstraction layer of one drone.
ual:
  backend: simulator          # simulator (its autopilot over DDS) or mavlink (PX4 / ArduPilot, docs/autopilots.md)
  watchdog_timeout: 0.5       # s without a velocity setpoint -> hold
  state_timeout: 1.0          # s without autopilot state -> emergency
  min_takeoff_altitude: 1.0
  fleet_state_rate: 10        # Hz of the telemetry that crosses the radio link
  tick_rate: 20               # Hz of the watchdogs
  # How long the vehicle takes to take off, land, speed up and settle at a go-to's end, by the autopilot
  # the backend flies: the planner's figures for this drone (announced on cinefleet/vehicle_profile), and
  # a go-to's acceleration. ArduPilot's and PX4's were measured on their SITL firmware with default
  # parameters (docs/autopilots.md).
  timing:
    simulator: {takeoff_delay: 0.0, climb_rate: 2.0, acceleration: 3.5, landing_speed: 1.0, landing_speed_low: 1.0,
                landing_low_altitude: 0.0, landing_delay: 1.0, arrival_delay: 0.0}
    ardupilot: {takeoff_delay: 4.5, climb_rate: 2.5, acceleration: 2.2, landing_speed: 1.5, landing_speed_low: 0.5,
                landing_low_altitude: 10.0, landing_delay: 2.5, arrival_delay: 3.0}
    px4: {takeoff_delay: 5.9, climb_rate: 1.5, acceleration: 2.0, landing_speed: 1.1, landing_speed_low: 0.7,
          landing_low_altitude: 5.0, landing_delay: 11.5, arrival_delay: 1.0}
  sim_radio:                  # a bad link for the fleet telemetry this drone sends (tests; 0 on real hardware)
    loss: 0.0                 # share of samples lost
    delay: 0.0                # s (mission time) each sample arrives late ...
    jitter: 0.0               # ... +- this (uniform)
  mavlink:                    # ual.backend mavlink: the autopilot's link and ids
    url: "udp://:14540"       # udp://[HOST]:PORT (listen), udpout://HOST:PORT, serial://DEVICE:BAUD
    system_id: 191            # ours: the companion computer
    component_id: 191         # MAV_COMP_ID_ONBOARD_COMPUTER
    autopilot_system_id: 0    # 0: the first autopilot heard on the link (PX4 SITL instance N is N + 1)
    autopilot_component_id: 1
    autopilot: auto           # auto (from its HEARTBEAT), px4 or ardupilot
    link_timeout: 1.0         # s without any frame from the autopilot -> emergency
    heartbeat_timeout: 3.5    # s without its heartbeat (its telemetry still coming) -> emergency
    ready_timeout: 90         # s a take-off waits for the autopilot to be ready to arm (GPS fix, EKF, pre-arm)
    arming_grace: 10          # s after it looks ready in which a refused arming is tried again (checks settling)
    setpoint_rate: 30         # Hz of the offboard setpoint stream (20 to 200)
    offboard_prestream: 0.3   # s of setpoints before PX4 is asked for OFFBOARD
    telemetry_rate: 50        # Hz of position and attitude asked with SET_MESSAGE_INTERVAL
    command_timeout: 0.5      # s per try of a command
    command_retries: 3        # tries after the first
    require_fence: true       # no take-off until the autopilot accepted the mission's geofence and zones
    fence_full_height: 120    # m: zones from the ground to at least this go into the autopilot's fence
    px4_events: ""            # PX4's events metadata (its build's etc/extras/all_events.json.xz): its EVENT
                              # messages, its arming checks' among them, read in words; "": logged by their id
    drag_compensation:        # learn what the autopilot's velocity loop leaves out at speed, and send it as
      enabled: true           # acceleration with the reference (PX4 trails its setpoint by metres without)
      learning_rate: 0.15     # 1/(m s^2): per metre the vehicle trails its target, per second
      max_gain: 2.0           # 1/s
    estimate_disagreement:    # the autopilot's velocity estimate against its position estimate's change, sent
      enabled: true           # with the target's velocity (PX4 on SIH held a hover 0.3-0.5 m off without)
      time_constant: 1.0      # s it is averaged over
      max_speed: 1.0          # m/s: the most of it sent
    signing_key: ""           # 64 hex digits: sign what is sent, accept only frames signed with it (host file)
    gimbal_component_id: 0    # who reports the gimbal's attitude: 0 whichever of the autopilot's components does
                              # (the autopilot itself for a servo mount or PX4's own, 154 a MAVLink gimbal)
    camera_component_id: 100  # MAV_COMP_ID_CAMERA
    camera_max_zoom: 8        # the lens's longest focal length over its widest (zoom is sent as a share of it)
    gimbal:                   # its stops, relative to the body (the status has no "at the stop" flag)
      pan_limit_deg: 175
      tilt_min_deg: -30       # tilt positive down
      tilt_max_deg: 100
      roll_limit_deg: 40
