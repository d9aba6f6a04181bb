# Every canonical shot type, noise-free, on virtual-traj: three drones, three chained shots each, on GO;
# and a fourth drone filming a GPS-tracked target (sigma 1.5 m at 10 Hz) from 40 m.
cinefleet: 1
mission: {id: every-shot-type}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: -60, y: -20}, sim: {gps_noise: 0}}
  - {id: d2, home: {x: 0, y: 40}, sim: {gps_noise: 0}}
  - {id: d3, home: {x: 0, y: -80}, sim: {gps_noise: 0}}
  - {id: d4, home: {x: -80, y: -150}, sim: {gps_noise: 0}}
targets:
  - id: runner
    source: gps
    sim: {route: [{x: -80, y: -110}, {x: 100, y: -110}], speed: 3.0, start: {event: GO}, gps_noise: 1.5}
events:
  - {id: GO, expected_at: 22}
shots:
  - {id: static, type: static, start: {event: GO}, duration: 12, rt: {mode: virtual-traj, path: [{x: -60, y: 0}], heading: 90},
     st: {type: none}, params: {z_0: 12, pan_s: -30, tilt_s: 20, pan_e: 30, tilt_e: 35}}
  - {id: elevator, type: elevator, start: {after: static}, duration: 12, rt: {mode: virtual-traj, path: [{x: -60, y: 10}]},
     st: {type: virtual}, params: {z_s: 4, z_e: 16}}
  - {id: orbit, type: orbit, start: {after: elevator}, duration: 15, rt: {mode: virtual-traj, path: [{x: -60, y: 10}]},
     st: {type: virtual}, params: {r_0: 15, azimuth_s: 0, angular_speed: 6, z_0: 8}}
  - {id: chase, type: chase, start: {event: GO}, duration: 15, rt: {mode: virtual-traj, path: [{x: 0, y: 60}, {x: 100, y: 60}], speed: 3},
     st: {type: virtual}, params: {x_s: -15, x_e: -8, z_0: 4}}
  - {id: lead, type: lead, start: {after: chase}, duration: 15, rt: {mode: virtual-traj, path: [{x: 40, y: 60}, {x: 140, y: 60}], speed: 3},
     st: {type: virtual}, params: {x_s: 10, x_e: 15, z_0: 3}}
  - {id: establish, type: establish, start: {after: lead}, duration: 15, rt: {mode: virtual-traj, path: [{x: 70, y: 60}, {x: 170, y: 60}], speed: 2},
     st: {type: virtual}, params: {x_s: 40, x_e: 12, z_s: 20, z_e: 5}}
  - {id: fly-through, type: fly-through, start: {event: GO}, duration: 15, rt: {mode: virtual-traj, path: [{x: 0, y: -60}, {x: 40, y: -60}], speed: 2.5},
     st: {type: none}, params: {z_0: 6, pan_s: -20, tilt_s: 10, pan_e: 20, tilt_e: 20}}
  - {id: lateral, type: lateral, start: {after: fly-through}, duration: 15, rt: {mode: virtual-traj, path: [{x: 40, y: -60}, {x: 100, y: -60}], speed: 3},
     st: {type: virtual}, params: {y_0: -12, z_0: 3}}
  - {id: flyby, type: flyby, start: {after: lateral}, duration: 15, rt: {mode: virtual-traj, path: [{x: 90, y: -60}, {x: 150, y: -60}], speed: 2},
     st: {type: virtual}, params: {x_s: -10, x_e: 10, y_0: 9, z_0: 4}}
  # A real ST: a lateral 40 m beside a GPS-tracked runner (sigma 1.5 m at 10 Hz), RT and ST the target.
  - {id: real-st, type: lateral, start: {event: GO}, duration: 30, rt: {mode: actual-target, target: runner},
     st: {type: real, target: runner}, params: {y_0: -40, z_0: 3}}
