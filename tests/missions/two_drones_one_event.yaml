# Integration test mission: one event-triggered shot per drone (static and lateral), noise-free GPS.
cinefleet: 1
mission: {id: two-drones-one-event}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: alpha, home: {x: 12, y: -12}, sim: {gps_noise: 0}}
  - {id: bravo, home: {x: -12, y: -12}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 14}
shots:
  - id: hover
    type: static
    drone: alpha                # pinned: the cheapest plan crosses the drones' paths after take-off
    start: {event: GO, delay: 0.5}
    duration: 10
    rt: {mode: virtual-traj, path: [{x: 10, y: 0}], heading: 90}
    st: {type: none}
    params: {z_0: 8, pan_s: 0, tilt_s: 15, pan_e: 30, tilt_e: 25}
  - id: track
    type: lateral
    drone: bravo
    start: {event: GO, delay: 0.5}
    duration: 10
    rt: {mode: virtual-traj, path: [{x: -10, y: 0}, {x: 30, y: 0}], speed: 2.5}
    st: {type: virtual}
    params: {y_0: -8, z_0: 3}
