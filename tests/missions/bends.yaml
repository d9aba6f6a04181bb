# A real scene, as a new user writes one: four drones film one cyclist (GPS sigma 1 m, 4 m/s) on a road
# that bends by 45 degrees twice, with every shot type. Eight sequences start on START_RACE, chained and
# delayed over 90 s; the drones' waits and transits cross the others' shots near the road.
cinefleet: 1
mission: {id: bends, description: "Every shot type round two 45-degree bends, one GPS-tracked cyclist"}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: d1, home: {x: -20, y: -40}, max_speed: 10}
  - {id: d2, home: {x: 0, y: -40}, max_speed: 10}
  - {id: d3, home: {x: 20, y: -40}, max_speed: 10}
  - {id: d4, home: {x: 40, y: -40}, max_speed: 10}
targets:
  - id: cyclist
    source: gps
    # East 120 m, a 45-degree bend left, 85 m north-east, a 45-degree bend right, east again.
    sim: {route: [{x: 0, y: 0}, {x: 120, y: 0}, {x: 180, y: 60}, {x: 300, y: 60}], speed: 4.0, acceleration: 1.5,
          start: {event: START_RACE}, gps_noise: 1.0}
events:
  - {id: START_RACE, expected_at: 30}
shots:
  # The road, as the director drew it for the rails (the corners as points).
  - {id: side, type: lateral, framing: medium, start: {event: START_RACE}, duration: 25,
     rt: {mode: virtual-path, target: cyclist, path: [{x: 0, y: 0}, {x: 120, y: 0}, {x: 180, y: 60}]},
     st: {type: real, target: cyclist}, params: {y_0: -15, z_0: 5}}
  - {id: pass, type: flyby, framing: medium, start: {after: side}, duration: 15,
     rt: {mode: virtual-path, target: cyclist, path: [{x: 0, y: 0}, {x: 120, y: 0}, {x: 180, y: 60}, {x: 300, y: 60}]},
     st: {type: real, target: cyclist}, params: {x_s: -12, x_e: 12, y_0: 10, z_0: 4}}
  - {id: follow, type: chase, framing: long, start: {event: START_RACE, delay: 15}, duration: 25,
     rt: {mode: actual-target, target: cyclist},
     st: {type: real, target: cyclist}, params: {x_s: -15, x_e: -10, z_0: 5}}
  - {id: ahead, type: lead, framing: long, start: {after: follow}, duration: 20,
     rt: {mode: actual-target, target: cyclist},
     st: {type: real, target: cyclist}, params: {x_s: 12, x_e: 15, z_0: 5}}
  - {id: overview, type: static, framing: very-long, start: {event: START_RACE}, duration: 15,
     rt: {mode: virtual-traj, path: [{x: 90, y: 20}], heading: 180},
     st: {type: none}, params: {z_0: 18, pan_s: -30, tilt_s: 25, pan_e: 20, tilt_e: 35}}
  - {id: rise, type: elevator, framing: long, start: {after: overview}, duration: 12,
     rt: {mode: virtual-traj, path: [{x: 150, y: 30}]},
     st: {type: virtual}, params: {z_s: 5, z_e: 20}}
  - {id: circle, type: orbit, framing: medium, start: {event: START_RACE, delay: 55}, duration: 20,
     rt: {mode: actual-target, target: cyclist},
     st: {type: real, target: cyclist}, params: {r_0: 15, azimuth_s: 90, angular_speed: 9, z_0: 12}}
  - {id: wide, type: establish, framing: extreme-long, start: {event: START_RACE, delay: 40}, duration: 20,
     rt: {mode: virtual-path, target: cyclist, path: [{x: 120, y: 0}, {x: 180, y: 60}, {x: 300, y: 60}]},
     st: {type: real, target: cyclist}, params: {x_s: 50, x_e: 30, z_s: 25, z_e: 10}}
  # The rails over the road's bends, flown at the rider's speed: the drone's own path turns.
  - {id: over-road, type: fly-through, framing: long, start: {event: START_RACE, delay: 5}, duration: 20,
     rt: {mode: virtual-traj, path: [{x: 60, y: 0}, {x: 120, y: 0}, {x: 180, y: 60}], speed: 4.0},
     st: {type: none}, params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 0, tilt_e: 30}}
  - {id: rail-side, type: lateral, framing: long, start: {event: START_RACE, delay: 75}, duration: 25,
     rt: {mode: virtual-traj, path: [{x: 150, y: 30}, {x: 180, y: 60}, {x: 300, y: 60}], speed: 4.0},
     st: {type: virtual}, params: {y_0: 12, z_0: 4}}
