# Several-host fault test (tests/integration/multi_host_test.cpp): the ground's link goes down from t=26
# to t=36 s. The GO shots (16-31 s) are flown through it; LATER, raised at 34 s while the link is down,
# reaches the drones when it comes back, and their LATER shots start late, and say so.
cinefleet: 1
mission: {id: link-outage}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: drone1, home: {x: 12, y: -12}, sim: {gps_noise: 0}}
  - {id: drone2, home: {x: -12, y: -12}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 16}
  - {id: LATER, expected_at: 34}
shots:
  - {id: hover-1, type: static, drone: drone1, start: {event: GO}, duration: 15,
     rt: {mode: virtual-traj, path: [{x: 10, y: 0}], heading: 90}, st: {type: none},
     params: {z_0: 8, pan_s: 0, tilt_s: 15, pan_e: 30, tilt_e: 25}}
  - {id: track-2, type: lateral, drone: drone2, start: {event: GO}, duration: 15,
     rt: {mode: virtual-traj, path: [{x: -10, y: 0}, {x: -10, y: 40}], speed: 2.0}, st: {type: virtual},
     params: {y_0: -8, z_0: 3}}
  - {id: later-1, type: static, drone: drone1, start: {event: LATER}, duration: 8,
     rt: {mode: virtual-traj, path: [{x: 10, y: 5}], heading: 90}, st: {type: none},
     params: {z_0: 8, pan_s: 0, tilt_s: 15, pan_e: 0, tilt_e: 15}}
  - {id: later-2, type: static, drone: drone2, start: {event: LATER}, duration: 8,
     rt: {mode: virtual-traj, path: [{x: -10, y: 35}], heading: 0}, st: {type: none},
     params: {z_0: 8, pan_s: 0, tilt_s: 15, pan_e: 0, tilt_e: 15}}
