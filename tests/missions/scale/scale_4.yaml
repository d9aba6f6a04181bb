# Scale mission: 4 drones, each flying one lateral shot along its own rail, the rails
# parallel and 12 m apart, all on GO at t=40 s: the load of a fleet, not a scene. Written by hand from
# one pattern: drone k's home is at (-30, 12k), its rail from (0, 12k) to (60, 12k) at 2 m/s.
cinefleet: 1
mission: {id: scale-4}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: -30, y: 0}, sim: {gps_noise: 0}}
  - {id: d2, home: {x: -30, y: 12}, sim: {gps_noise: 0}}
  - {id: d3, home: {x: -30, y: 24}, sim: {gps_noise: 0}}
  - {id: d4, home: {x: -30, y: 36}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 40}
shots:
  - {id: lateral-1, type: lateral, start: {event: GO}, duration: 25, drone: d1,
     rt: {mode: virtual-traj, path: [{x: 0, y: 0}, {x: 60, y: 0}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-2, type: lateral, start: {event: GO}, duration: 25, drone: d2,
     rt: {mode: virtual-traj, path: [{x: 0, y: 12}, {x: 60, y: 12}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-3, type: lateral, start: {event: GO}, duration: 25, drone: d3,
     rt: {mode: virtual-traj, path: [{x: 0, y: 24}, {x: 60, y: 24}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-4, type: lateral, start: {event: GO}, duration: 25, drone: d4,
     rt: {mode: virtual-traj, path: [{x: 0, y: 36}, {x: 60, y: 36}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
