#cinefleet - simulator : the embedded default "hardware" — vehicles with their autopilots, gimbals,
#cameras, and targets with GPS devices.
simulator:
  physics_rate: 100         # Hz of mission time
  state_rate: 50            # autopilot and gimbal state publications, Hz
  truth_rate: 50            # ground-truth rows, Hz
  seed: 1
  vehicles: all             # whose vehicles it is: all, none, or drone ids separated by commas (a
#several - host run : each drone host simulates its own)
  target_devices: true      # it is the targets' GPS devices (one simulator of a several-host run)
  vehicle:
    max_horizontal_speed: 10.0
    max_climb_rate: 3.0
    max_descent_rate: 2.0
    max_acceleration: 4.0
    velocity_time_constant: 0.3
    max_yaw_rate: 1.5
    yaw_time_constant: 0.15
    battery_effort_gain: 0.3
  autopilot:
    takeoff_speed: 2.0
    landing_speed: 1.0
    position_gain: 1.2
    offboard_timeout: 1.0
  gimbal:
    rate_time_constant: 0.04
    max_rate: 3.0
    pan_limit_deg: 175
    tilt_min_deg: -30
    tilt_max_deg: 100
    roll_limit_deg: 40
    command_timeout: 0.3
  gps:
    rate: 10                # target GPS fixes per second
    delay: 0.1              # seconds from fix to delivery
  camera:
    image_rate: 10          # rendered camera images per second and drone (only while a reader is matched)
    jpeg_quality: 85
  mavlink:                  # each simulated drone's autopilot served over MAVLink 2 (ual.backend mavlink)
    enabled: false
    dialect: px4            # px4 or ardupilot: whose behaviour it has (docs/autopilots.md)
    bind: 127.0.0.1         # the address its UDP ports listen on
    base_port: 14560        # drone i of the mission (from 0) on base_port + i
    offboard_loss_timeout: 1.0  # s, PX4's COM_OF_LOSS_T: OFFBOARD without setpoints -> failsafe hold
    guided_timeout: 3.0     # s, ArduPilot's GUID_TIMEOUT: a stale velocity target -> stop
    camera_max_zoom: 8      # its lens: the zoom a 100 % MAV_CMD_SET_CAMERA_ZOOM range gives
    reject_fence: false     # a fault: the autopilots refuse any fence (MAV_MISSION_DENIED)
    battery_low: 0.15       # charge below which its battery failsafe says LOW (PX4's BAT_LOW_THR; on
                            # ArduPilot a crew's BATT_FS_LOW_MAH or BATT_LOW_VOLT)
    booted_before: 60       # s each autopilot was on before the mission: its GPS fix and EKF (ArduPilot's: 40 s)
                            # behind it; 0: the take-off waits for them, as a drone switched on at the start
    signing_key: ""         # 64 hex digits: its links signed, unsigned frames refused (as ual.mavlink.signing_key)
