# Collision avoidance scenario: eight drones on a 30 m circle fly through its centre to the opposite
# side at the same altitude; without avoidance all eight meet at (0, 0, 10) 7.5 s after GO.
cinefleet: 1
mission: {id: avoid-eight-converging}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: 36.0, y: 0.0}, sim: {gps_noise: 0}}
  - {id: d2, home: {x: 25.5, y: 25.5}, sim: {gps_noise: 0}}
  - {id: d3, home: {x: 0.0, y: 36.0}, sim: {gps_noise: 0}}
  - {id: d4, home: {x: -25.5, y: 25.5}, sim: {gps_noise: 0}}
  - {id: d5, home: {x: -36.0, y: 0.0}, sim: {gps_noise: 0}}
  - {id: d6, home: {x: -25.5, y: -25.5}, sim: {gps_noise: 0}}
  - {id: d7, home: {x: -0.0, y: -36.0}, sim: {gps_noise: 0}}
  - {id: d8, home: {x: 25.5, y: -25.5}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 50}
shots:
  - id: through1
    type: fly-through
    drone: d1
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 30.0, y: 0.0}, {x: -30.0, y: -0.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through2
    type: fly-through
    drone: d2
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 21.2, y: 21.2}, {x: -21.2, y: -21.2}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through3
    type: fly-through
    drone: d3
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 0.0, y: 30.0}, {x: -0.0, y: -30.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through4
    type: fly-through
    drone: d4
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -21.2, y: 21.2}, {x: 21.2, y: -21.2}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through5
    type: fly-through
    drone: d5
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -30.0, y: 0.0}, {x: 30.0, y: -0.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through6
    type: fly-through
    drone: d6
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -21.2, y: -21.2}, {x: 21.2, y: 21.2}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through7
    type: fly-through
    drone: d7
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -0.0, y: -30.0}, {x: 0.0, y: 30.0}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
  - id: through8
    type: fly-through
    drone: d8
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 21.2, y: -21.2}, {x: -21.2, y: 21.2}], speed: 4}
    st: {type: none}
    params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}
