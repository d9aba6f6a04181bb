# cinefleet-visual-detector: target-like blobs in the camera images of one drone.
visual_detector:
  min_saturation: 0.6   # HSV saturation (0..1) of a target's colour; ground, water and sky stay below
  min_value: 0.35       # HSV value (0..1)
  min_area: 6           # pixels
