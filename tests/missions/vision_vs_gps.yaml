# Vision against GPS on the same run: one cyclist (GPS device, sigma 1.5 m at 10 Hz, and seen by the
# cameras), two drones filming it with the same lateral shot from either side of the road. Run with
# `--set drone2:shot_executor.vision.enabled=false`, drone2 points by GPS only. The cyclist rides under
# a bridge 15 s after the start: hidden from the cameras for 2 s.
cinefleet: 1
mission: {id: vision-vs-gps}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: drone1, home: {x: -60, y: -30}}
  - {id: drone2, home: {x: -60, y: 30}}
targets:
  - id: cyclist
    source: gps+visual
    sim: {route: [{x: -60, y: 0}, {x: 120, y: 0}], speed: 3.0, start: {event: GO}, gps_noise: 1.5,
          hidden: [{after: 15, for: 2}]}
events:
  - {id: GO, expected_at: 20}
shots:
  - {id: vision-side, type: lateral, framing: medium, start: {event: GO}, duration: 30, drone: drone1,
     rt: {mode: virtual-path, target: cyclist, path: [{x: -60, y: 0}, {x: 120, y: 0}]},
     st: {type: real, target: cyclist}, params: {y_0: -25, z_0: 6}}
  - {id: gps-side, type: lateral, framing: medium, start: {event: GO}, duration: 30, drone: drone2,
     rt: {mode: virtual-path, target: cyclist, path: [{x: -60, y: 0}, {x: 120, y: 0}]},
     st: {type: real, target: cyclist}, params: {y_0: 25, z_0: 6}}
