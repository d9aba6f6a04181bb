# A fault test: drone1's battery fails (drops to 10 %) in the middle of its shot "tower". The
# closest landing site is the bank, 50 m south, behind a no-fly zone (the audience stand): drone1 flies
# round it and lands there, while its next shot, "finish", is re-planned onto drone2.
cinefleet: 1
mission: {id: contingency-battery}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
map:
  geofence: [{x: -120, y: -90}, {x: 120, y: -90}, {x: 120, y: 90}, {x: -120, y: 90}]
  no_fly_zones:
    - {id: audience, polygon: [{x: 45, y: -32}, {x: 75, y: -32}, {x: 75, y: -20}, {x: 45, y: -20}], floor: 0, ceiling: 120}
  landing_sites:
    - {id: bank, position: {x: 60, y: -55}}
drones:
  - {id: drone1, home: {x: -60, y: 0}, sim: {faults: [{at: 65, battery: 0.10}]}}
  - {id: drone2, home: {x: -60, y: 10}}
events:
  - {id: GO, expected_at: 55}
  - {id: FINISH, expected_at: 115}
shots:
  - {id: tower, type: static, start: {event: GO}, duration: 25, drone: drone1,
     rt: {mode: virtual-traj, path: [{x: 60, y: 0}], heading: 180}, st: {type: none},
     params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 20, tilt_e: 20}}
  - {id: start_line, type: static, start: {event: GO}, duration: 10, drone: drone2,
     rt: {mode: virtual-traj, path: [{x: -40, y: 25}], heading: 0}, st: {type: none},
     params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 20, tilt_e: 20}}
  - {id: finish, type: static, start: {event: FINISH}, duration: 10,
     rt: {mode: virtual-traj, path: [{x: 50, y: 10}], heading: 180}, st: {type: none},
     params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 20, tilt_e: 20}}
