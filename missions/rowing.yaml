# The paper's rowing mission (section V.B, Fig. 9): two drones, three shots, both tracks on START_RACE.
# Boats row east along the lake (y = 0); one carries a GPS device (boat1, sigma 1.5 m at 10 Hz).
# Drone 1: a fly-through from the bank over the water, then a static shot 10 m higher panning left.
# Drone 2: a lateral over the green area beside the bank, 50 m from the GPS boat and 3 m up, tracking it;
# then, when the boat's estimate reaches the finish line (an `auto` event), a static shot filming it cross.
cinefleet: 1
mission: {id: rowing, description: "Bothkamp lake rowing mock-up: 2 drones, 3 shots, a GPS boat"}
origin: {lat: 54.1985, lon: 10.1242, alt: 25}
map:
  geofence: [{x: -100, y: -120}, {x: 300, y: -120}, {x: 300, y: 80}, {x: -100, y: 80}]
  landing_sites: [{id: bank, position: {x: 0, y: -70}}]
drones:
  - {id: drone1, home: {x: 10, y: -75}}
  - {id: drone2, home: {x: -5, y: -75}}
targets:
  - id: boat1
    source: gps
    sim: {route: [{x: 0, y: 0}, {x: 250, y: 0}], speed: 3.0, start: {event: START_RACE}, gps_noise: 1.5}
events:
  - {id: START_RACE, expected_at: 25, trigger: manual}
  - {id: FINISH_LINE, expected_at: 83, trigger: auto, when: {target: boat1, reaches: {x: 180, y: 0}, radius: 5}}
shots:
  - id: over-water
    type: fly-through
    framing: long
    start: {event: START_RACE}
    duration: 25
    rt: {mode: virtual-traj, path: [{x: 30, y: -45}, {x: 45, y: -5}], speed: 1.7}
    st: {type: none}
    params: {z_0: 6, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 25}
  - id: rise-and-pan
    type: static
    framing: very-long
    start: {after: over-water}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 45, y: -5}], heading: 0}
    st: {type: none}
    params: {z_0: 16, pan_s: 0, tilt_s: 20, pan_e: 60, tilt_e: 20}
  - id: boat-lateral
    type: lateral
    framing: long
    start: {event: START_RACE}
    duration: 45
    rt: {mode: actual-target, target: boat1}
    st: {type: real, target: boat1}
    params: {y_0: -50, z_0: 3}
  - id: finish-line
    type: static
    framing: medium
    start: {event: FINISH_LINE}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 180, y: -30}], heading: 90}
    st: {type: real, target: boat1}
    params: {z_0: 10}
