# cinefleet-ual: the vehicle abstraction layer of one drone.
ual:
  backend: simulator          # the only backend so far; real autopilots implement the same hooks
  watchdog_timeout: 0.5       # s without a velocity setpoint -> hold
  state_timeout: 1.0          # s without autopilot state -> emergency
  min_takeoff_altitude: 1.0
  fleet_state_rate: 10        # Hz of the telemetry that crosses the radio link
  tick_rate: 20               # Hz of the watchdogs
  sim_radio:                  # a bad link for the fleet telemetry this drone sends (tests; 0 on real hardware)
    loss: 0.0                 # share of samples lost
    delay: 0.0                # s (mission time) each sample arrives late ...
    jitter: 0.0               # ... +- this (uniform)
