# cinefleet-collision-avoidance: reactive avoidance of the other drones (3-D ORCA), on board one drone.
collision_avoidance:
  enabled: true               # false: conflicts are still predicted and reported, but not avoided
  rate: 20                    # Hz (mission time) of the avoidance step
  min_separation: 3.0         # m that must always stay between two drones
  buffer: 2.0                 # m kept on top of it: tracking error and the other's unknown acceleration
  age_inflation: 2.0          # m of radius per second of a neighbour state's age (the link is late)
  neighbour_timeout: 1.0      # s: a drone silent this long is forgotten
  range: 80.0                 # m: drones further away are not considered
  max_speed: 6.0              # m/s of an avoidance velocity
  hold_time: 1.0              # s a warning stays active after its last conflict
  right_of_way_age: 0.5       # s: a shooting drone leaves the avoidance to the other only while its state is this fresh
  time_horizon: 6.0           # s ahead that conflicts are avoided
  time_step: 0.2              # s in which an overlap (closer than the radius) is to be resolved
  tie_break_speed: 0.5        # m/s: head-on ties are broken to the right (both pass on their right)
  wanted_timeout: 0.3         # s without the executor's wanted velocity: taken as "stay"
