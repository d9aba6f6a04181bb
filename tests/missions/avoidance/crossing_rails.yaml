# Collision avoidance scenario: two concurrent lateral shots whose rails cross at (0, 0). The drones fly
# 10 m to the left of their rails at the same altitude, and both reach (-10, 10) 7.5 s after GO.
cinefleet: 1
mission: {id: avoid-crossing-rails}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
drones:
  - {id: alpha, home: {x: -44, y: 10}, sim: {gps_noise: 0}}
  - {id: bravo, home: {x: -10, y: -24}, sim: {gps_noise: 0}}
events:
  - {id: GO, expected_at: 45}
shots:
  - id: along-x
    type: lateral
    drone: alpha
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: -40, y: 0}, {x: 40, y: 0}], speed: 4}
    st: {type: virtual}
    params: {y_0: 10, z_0: 10}
  - id: along-y
    type: lateral
    drone: bravo
    start: {event: GO}
    duration: 15
    rt: {mode: virtual-traj, path: [{x: 0, y: -20}, {x: 0, y: 60}], speed: 4}
    st: {type: virtual}
    params: {y_0: 10, z_0: 10}
