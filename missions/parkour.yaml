# The paper's parkour mission (section V.B, Fig. 8): two drones, five shots, all after START_RACE (t = 20 s).
# Runners move left to right (west to east) through the parkour area along y = 0, x 0..60, at ~1.5 m/s.
# Drone 1: a fly-through approaching the scene on its own rail, then a flyby against the runners' motion.
# Drone 2: a static overview, a lateral along the scene, a quarter orbit around its final part.
# The RT is virtual (virtual-traj) for every shot; ST none for the static and fly-through, virtual otherwise.
cinefleet: 1
mission: {id: parkour, description: "Bothkamp parkour mock-up: 2 drones, 5 shots on START_RACE"}
origin: {lat: 54.2026, lon: 10.1205, alt: 30}
map:
  geofence: [{x: -80, y: -70}, {x: 110, y: -70}, {x: 110, y: 70}, {x: -80, y: 70}]
  no_fly_zones:
    - {id: spectators, polygon: [{x: 5, y: 18}, {x: 55, y: 18}, {x: 55, y: 30}, {x: 5, y: 30}], floor: 0, ceiling: 40}
drones:
  - {id: drone1, home: {x: -45, y: -20}}
  - {id: drone2, home: {x: 20, y: -45}}
events:
  - {id: START_RACE, expected_at: 20, trigger: manual}
shots:
  # drone 1
  - id: approach
    type: fly-through
    framing: long
    start: {event: START_RACE}
    duration: 18
    rt: {mode: virtual-traj, path: [{x: -40, y: -8}, {x: -20, y: -4}, {x: -2, y: 0}], speed: 2.1}
    st: {type: none}
    params: {z_0: 7, pan_s: 0, tilt_s: 15, pan_e: 0, tilt_e: 30}
  - id: pass-back
    type: flyby
    framing: medium
    start: {after: approach}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 27, y: 0}, {x: 60, y: 0}], speed: 1.5}
    st: {type: virtual}
    params: {x_s: 20, x_e: -20, y_0: 9, z_0: 5}
  # drone 2
  - id: overview
    type: static
    framing: extreme-long
    start: {event: START_RACE}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 30, y: -28}], heading: 90}
    st: {type: none}
    params: {z_0: 16, pan_s: -35, tilt_s: 30, pan_e: 35, tilt_e: 30}
  - id: side-along
    type: lateral
    framing: medium
    start: {after: overview}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 22, y: 0}, {x: 52, y: 0}], speed: 1.5}
    st: {type: virtual}
    params: {y_0: -12, z_0: 3}
  - id: final-orbit
    type: orbit
    framing: medium-close-up
    start: {after: side-along}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 56, y: 0}]}
    st: {type: virtual}
    params: {r_0: 12, azimuth_s: -90, angular_speed: 6, z_0: 5}
