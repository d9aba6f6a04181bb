# Collision avoidance scenario: two drones fly fly-through shots along one line, towards each other, at
# the same altitude; without avoidance they meet at (0, 0, 10) 7.5 s after GO.
cinefleet: 1
mission: {id: avoid-head-on}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: west, home: {x: -34, y: 0}, sim: {gps_noise: 0}}
  - {id: east, home: {x: 34, y: 0}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 45}
shots:
  - id: eastbound
    type: fly-through
    drone: west
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -30, y: 0}, {x: 30, y: 0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: westbound
    type: fly-through
    drone: east
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 30, y: 0}, {x: -30, y: 0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
