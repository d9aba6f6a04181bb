# A no-fly zone (a grandstand, ground to 120 m) between the drone's home and its shot: the go-to there
# and the way home must go around it, 3 m clear (planner.zone_margin).
cinefleet: 1
mission: {id: no-fly-detour}
origin: {lat: 37.4106, lon: -6.0016, alt: 10}
map:
  geofence: [{x: -100, y: -60}, {x: 100, y: -60}, {x: 100, y: 60}, {x: -100, y: 60}]
  no_fly_zones:
    - {id: grandstand, polygon: [{x: -15, y: -20}, {x: 15, y: -20}, {x: 15, y: 20}, {x: -15, y: 20}], floor: 0, ceiling: 120}
drones:
  - {id: drone1, home: {x: -60, y: 0}}
events:
  - {id: GO, expected_at: 60}
shots:
  - {id: overview, type: static, start: {event: GO}, duration: 10, rt: {mode: virtual-traj, path: [{x: 60, y: 0}], heading: 180},
     st: {type: none}, params: {z_0: 10, pan_s: 0, tilt_s: 20, pan_e: 20, tilt_e: 20}}
