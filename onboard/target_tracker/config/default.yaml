# cinefleet-target-tracker: fuses the GPS fixes of every actual target into estimates, on board one drone.
target_tracker:
  acceleration_noise: 0.1     # m^2/s^3, white-acceleration model (0.1: velocity within 0.5 m/s at sigma 2 m)
  initial_speed_sigma: 5.0    # m/s
  gate_chi2: 16.27            # innovation gate (3 dof, 99.9 %)
  restart_after_rejections: 5
  history: 2.0                # s of fixes kept to re-order late ones
  stale_after: 2.0            # s without an accepted fix -> estimate marked stale
  publish_rate: 20            # Hz
