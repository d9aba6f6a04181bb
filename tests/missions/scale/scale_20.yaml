# Scale mission: 20 drones, each flying one lateral shot along its own rail, the rails
# parallel and 12 m apart, all on GO at t=40 s: the load of a fleet, not a scene. Written by hand from
# one pattern: drone k's home is at (-30, 12k), its rail from (0, 12k) to (60, 12k) at 2 m/s.
cinefleet: 1
mission: {id: scale-20}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: -30, y: 0}, sim: {gps_noise: 0}}
  - {id: d2, home: {x: -30, y: 12}, sim: {gps_noise: 0}}
  - {id: d3, home: {x: -30, y: 24}, sim: {gps_noise: 0}}
  - {id: d4, home: {x: -30, y: 36}, sim: {gps_noise: 0}}
  - {id: d5, home: {x: -30, y: 48}, sim: {gps_noise: 0}}
  - {id: d6, home: {x: -30, y: 60}, sim: {gps_noise: 0}}
  - {id: d7, home: {x: -30, y: 72}, sim: {gps_noise: 0}}
  - {id: d8, home: {x: -30, y: 84}, sim: {gps_noise: 0}}
  - {id: d9, home: {x: -30, y: 96}, sim: {gps_noise: 0}}
  - {id: d10, home: {x: -30, y: 108}, sim: {gps_noise: 0}}
  - {id: d11, home: {x: -30, y: 120}, sim: {gps_noise: 0}}
  - {id: d12, home: {x: -30, y: 132}, sim: {gps_noise: 0}}
  - {id: d13, home: {x: -30, y: 144}, sim: {gps_noise: 0}}
  - {id: d14, home: {x: -30, y: 156}, sim: {gps_noise: 0}}
  - {id: d15, home: {x: -30, y: 168}, sim: {gps_noise: 0}}
  - {id: d16, home: {x: -30, y: 180}, sim: {gps_noise: 0}}
  - {id: d17, home: {x: -30, y: 192}, sim: {gps_noise: 0}}
  - {id: d18, home: {x: -30, y: 204}, sim: {gps_noise: 0}}
  - {id: d19, home: {x: -30, y: 216}, sim: {gps_noise: 0}}
  - {id: d20, home: {x: -30, y: 228}, sim: {gps_noise: 0}}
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
  - {id: lateral-5, type: lateral, start: {event: GO}, duration: 25, drone: d5,
     rt: {mode: virtual-traj, path: [{x: 0, y: 48}, {x: 60, y: 48}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-6, type: lateral, start: {event: GO}, duration: 25, drone: d6,
     rt: {mode: virtual-traj, path: [{x: 0, y: 60}, {x: 60, y: 60}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-7, type: lateral, start: {event: GO}, duration: 25, drone: d7,
     rt: {mode: virtual-traj, path: [{x: 0, y: 72}, {x: 60, y: 72}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-8, type: lateral, start: {event: GO}, duration: 25, drone: d8,
     rt: {mode: virtual-traj, path: [{x: 0, y: 84}, {x: 60, y: 84}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-9, type: lateral, start: {event: GO}, duration: 25, drone: d9,
     rt: {mode: virtual-traj, path: [{x: 0, y: 96}, {x: 60, y: 96}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-10, type: lateral, start: {event: GO}, duration: 25, drone: d10,
     rt: {mode: virtual-traj, path: [{x: 0, y: 108}, {x: 60, y: 108}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-11, type: lateral, start: {event: GO}, duration: 25, drone: d11,
     rt: {mode: virtual-traj, path: [{x: 0, y: 120}, {x: 60, y: 120}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-12, type: lateral, start: {event: GO}, duration: 25, drone: d12,
     rt: {mode: virtual-traj, path: [{x: 0, y: 132}, {x: 60, y: 132}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-13, type: lateral, start: {event: GO}, duration: 25, drone: d13,
     rt: {mode: virtual-traj, path: [{x: 0, y: 144}, {x: 60, y: 144}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-14, type: lateral, start: {event: GO}, duration: 25, drone: d14,
     rt: {mode: virtual-traj, path: [{x: 0, y: 156}, {x: 60, y: 156}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-15, type: lateral, start: {event: GO}, duration: 25, drone: d15,
     rt: {mode: virtual-traj, path: [{x: 0, y: 168}, {x: 60, y: 168}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-16, type: lateral, start: {event: GO}, duration: 25, drone: d16,
     rt: {mode: virtual-traj, path: [{x: 0, y: 180}, {x: 60, y: 180}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-17, type: lateral, start: {event: GO}, duration: 25, drone: d17,
     rt: {mode: virtual-traj, path: [{x: 0, y: 192}, {x: 60, y: 192}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-18, type: lateral, start: {event: GO}, duration: 25, drone: d18,
     rt: {mode: virtual-traj, path: [{x: 0, y: 204}, {x: 60, y: 204}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-19, type: lateral, start: {event: GO}, duration: 25, drone: d19,
     rt: {mode: virtual-traj, path: [{x: 0, y: 216}, {x: 60, y: 216}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
  - {id: lateral-20, type: lateral, start: {event: GO}, duration: 25, drone: d20,
     rt: {mode: virtual-traj, path: [{x: 0, y: 228}, {x: 60, y: 228}], speed: 2},
     st: {type: virtual}, params: {y_0: -6, z_0: 4}}
