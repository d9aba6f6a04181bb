# Collision avoidance scenario: four drones at the corners of a 50 m square swap corners along the
# diagonals at the same altitude; without avoidance all four meet at (0, 0, 10) 8.8 s after GO.
cinefleet: 1
mission: {id: avoid-four-corners}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: 28.0, y: 28.0}, sim: {gps_noise: 0}}
  - {id: d2, home: {x: -28.0, y: 28.0}, sim: {gps_noise: 0}}
  - {id: d3, home: {x: -28.0, y: -28.0}, sim: {gps_noise: 0}}
  - {id: d4, home: {x: 28.0, y: -28.0}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 45}
shots:
  - id: through1
    type: fly-through
    drone: d1
    start: {event: GO}
    duration: 17
    rt: {mode: virtual-traj, path: [{x: 25.0, y: 25.0}, {x: -25.0, y: -25.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through2
    type: fly-through
    drone: d2
    start: {event: GO}
    duration: 17
    rt: {mode: virtual-traj, path: [{x: -25.0, y: 25.0}, {x: 25.0, y: -25.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through3
    type: fly-through
    drone: d3
    start: {event: GO}
    duration: 17
    rt: {mode: virtual-traj, path: [{x: -25.0, y: -25.0}, {x: 25.0, y: 25.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through4
    type: fly-through
    drone: d4
    start: {event: GO}
    duration: 17
    rt: {mode: virtual-traj, path: [{x: 25.0, y: -25.0}, {x: -25.0, y: 25.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
