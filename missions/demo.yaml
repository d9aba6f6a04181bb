# The demo mission: two drones film a run along a straight track, both triggered by START_RACE.
# drone-free planning: the planner decides who flies what (two concurrent sequences -> two drones).
cinefleet: 1
mission: {id: demo, description: "Static overview + lateral tracking on START_RACE, then a second lateral"}
origin: {lat: 54.1717, lon: 10.1322, alt: 0}
map:
  geofence: [{x: -60, y: -80}, {x: 160, y: -80}, {x: 160, y: 80}, {x: -60, y: 80}]
  no_fly_zones:
    - {id: audience, polygon: [{x: 20, y: 25}, {x: 70, y: 25}, {x: 70, y: 40}, {x: 20, y: 40}], floor: 0, ceiling: 60}
drones:
  - {id: drone1, home: {x: -10, y: -30, z: 0}}
  - {id: drone2, home: {x: 2, y: -30, z: 0}}
targets:
  - id: runner
    source: gps
    sim: {route: [{x: 0, y: 0}, {x: 100, y: 0}], speed: 3.0, start: {event: START_RACE}, gps_noise: 1.5}
events:
  - {id: START_RACE, expected_at: 25, trigger: manual}
shots:
  - id: overview
    type: static
    framing: very-long
    start: {event: START_RACE, delay: 0}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 30, y: 0}], heading: 0}
    st: {type: none}
    params: {z_0: 15, pan_s: -40, tilt_s: 20, pan_e: 40, tilt_e: 30}
  - id: side-run
    type: lateral
    framing: medium
    start: {event: START_RACE}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 0, y: 0}, {x: 60, y: 0}], speed: 3.0}
    st: {type: virtual}
    params: {y_0: -15, z_0: 4}
  - id: finish-side
    type: lateral
    framing: long
    start: {after: overview}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 60, y: 0}, {x: 105, y: 0}], speed: 3.0}
    st: {type: virtual}
    params: {y_0: 12, z_0: 6}
