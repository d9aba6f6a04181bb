# cinefleet-scheduler: runs one drone's plan.
scheduler:
  mission_id: ""            # accept plans and events of this mission only; empty = any
  min_battery: 0.2          # below this the first action does not start
  state_timeout: 1.0        # s: older vehicle state counts as unhealthy
  tick_rate: 10             # Hz
  status_period: 1.0        # s between scheduler status publications (liveliness for the ground)
