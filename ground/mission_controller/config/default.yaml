# cinefleet-mission-controller: the ground station's mission controller.
mission_controller:
  schedule_events: false      # raise manual events at their expected_at (set by `cinefleet run`)
  event_lead: 0.0             # wall s from sending an event the ground times to its time: more than the
                              # link's delay and one repair (deploy/hosts/*.yaml: 0.4 on LTE), so drones start together
  scheduled_event_lead: 3.0   # wall s ahead an event is sent at its expected_at (schedule_events), at least
                              # event_lead: its time is known, so a longer lead costs nothing, and a shot on
                              # it may run up that long (planner.run_up) to be under way when it starts
  status_period: 1.0          # s between mission status publications
  tick_rate: 10               # Hz
  takeover_after: 2.0         # wall s after mission time 0: a controller started later is a restart and takes
                              # the mission up from the drones; one started before sends the plans
  adopt_window: 2.0           # wall s a controller started mid-mission listens to the drones before it takes
                              # the mission up (their statuses come at 2 Hz; on LTE, discovery takes longer)
  drone_timeout: 1.5          # wall-clock s without a drone's scheduler status (2 Hz): its stack is lost
  vehicle_timing_wait: 10.0   # wall s after mission time 0 the plans may wait for every drone to say how long its
                              # vehicle takes (cinefleet/vehicle_profile); a drone silent by then is planned
                              # with the planner's figures below
planner:
  takeoff_altitude: 10.0      # m above home
  # The timing of a drone whose vehicle layer does not say its own (each one does: ual.timing.*).
  climb_rate: 2.0             # m/s (time estimates)
  acceleration: 3.5           # m/s^2 a drone sets off and stops at on a go-to or take-off (time estimates:
                              # the simulator's drones lose 2.2-2.6 s a go-to at 8 m/s, 0.5 s a take-off)
  landing_speed: 1.0          # m/s (time estimates)
  cruise_fraction: 0.8        # of each drone's max_speed on go-to legs
  battery_reserve: 0.2        # fraction of endurance never planned
  reposition_threshold: 2.0   # m between chained shots beyond which a go-to is inserted
  arrival_margin: 3.0         # s early at a start pose
  late_start_limit: 15.0      # s a drone may reach a shot's start after its expected start and still fly it
  run_up: 3.0                 # s of flying start for a rail shot already moving at its start
  zone_margin: 3.0            # m a go-to keeps from no-fly zones and inside the geofence
  transit_floor: 2.0          # m above the origin a go-to may go down to, to pass under a zone (a bridge)
  transit_ceiling: 120.0      # m above the origin a go-to may climb to, to pass over one (a low building)
  transit_search_time: 0.05   # s OMPL's RRT* searches a go-to where a zone has a floor or ceiling in that band
  allow_partial: false        # true: fly the shots that can be covered, report the others (else refuse)
  conflict_separation: 5.0    # m: planned paths or shot references closer than this are reported as conflicts
  conflict_horizon: 6.0       # s: so are closing courses that come closer than conflict_course_separation
  conflict_course_separation: 10.0  # within it (avoidance acts on courses; flight strays from the plan by metres)
  resolve_conflicts: false    # fly a go-to that crosses another drone's way in a layer above it, where time
                              # allows (off: each try re-runs the conflict check, minutes on long missions)
  search_nodes: 1000000       # branch-and-bound nodes; beyond, the best assignment found (100 x 10: < 1 s)
