# The paper's regatta at Wannsee (section V.B): two drones wait for a manually triggered event, a static
# and a fly-through in parallel (ST none), then a flyby tracking the boats (the paper's visual ST; here
# the boats' GPS device, gps+visual source: vision comes with the perception issue).
# `cinefleet run missions/regatta.yaml --manual-events` waits for `cinefleet event START_REGATTA`.
cinefleet: 1
mission: {id: regatta, description: "Wannsee regatta: static and fly-through in parallel, then a flyby"}
origin: {lat: 52.4330, lon: 13.1720, alt: 30}
map:
  geofence: [{x: -120, y: -100}, {x: 250, y: -100}, {x: 250, y: 100}, {x: -120, y: 100}]
drones:
  - {id: drone1, home: {x: 25, y: -60}}
  - {id: drone2, home: {x: -55, y: -60}}
targets:
  - id: leaders
    source: gps+visual
    sim: {route: [{x: -60, y: 10}, {x: 200, y: 10}], speed: 3.0, start: {event: START_REGATTA}, gps_noise: 1.0}
events:
  - {id: START_REGATTA, expected_at: 25, trigger: manual}
shots:
  - id: wide-static
    type: static
    framing: extreme-long
    start: {event: START_REGATTA}
    duration: 30
    rt: {mode: virtual-traj, path: [{x: 10, y: -35}], heading: 90}
    st: {type: none}
    params: {z_0: 18, pan_s: -30, tilt_s: 25, pan_e: 30, tilt_e: 25}
  - id: sweep-in
    type: fly-through
    framing: long
    start: {event: START_REGATTA}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: -50, y: -40}, {x: -20, y: -15}, {x: 20, y: -10}], speed: 2.9}
    st: {type: none}
    params: {z_0: 8, pan_s: 30, tilt_s: 15, pan_e: 60, tilt_e: 20}
  - id: boats-flyby
    type: flyby
    framing: medium
    start: {after: sweep-in}
    duration: 25
    rt: {mode: virtual-path, target: leaders, path: [{x: -60, y: 10}, {x: 200, y: 10}]}
    st: {type: real, target: leaders}
    params: {x_s: -15, x_e: 15, y_0: -22, z_0: 6}
