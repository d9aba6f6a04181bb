# cinefleet-scheduler: runs one drone's plan.
scheduler:
  mission_id: ""            # accept plans and events of this mission only; empty = any
  min_battery: 0.2          # below this the first action does not start
  state_timeout: 1.0        # s: older vehicle state counts as unhealthy
  tick_rate: 10             # Hz
  restart_policy: resume    # started in flight (a restart): resume = fly the ground's plan of what is left,
                            # land = land at once at the closest reachable site
  plan_wait: 10.0           # wall s a scheduler started in flight waits for that plan before it lands
  status_period: 0.5        # s between scheduler status publications (the ground's sign of life: 3 per timeout)
  contingency:
    low_battery: 0.15       # in flight, below this charge: land at the closest reachable landing site
    gps_loss_timeout: 1.0   # s without a 3-D fix: land where it is (no position to fly anywhere by)
    # The ground link is watched through the mission controller's 1 Hz mission status. These two are
    # wall-clock seconds: a network's silences do not speed up with a simulation run at K times real time.
    link_timeout: 3.0       # s without a mission status: the link is lost
    link_policy: continue   # continue (fly the plan on) | hold (hover where it is) | land (at once)
    link_land_after: 60.0   # s of lost link after which continue and hold land too
