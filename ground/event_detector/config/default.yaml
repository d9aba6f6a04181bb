# cinefleet-event-detector: raises the mission's `auto` events from target estimates.
event_detector:
  max_interpolation_gap: 1.0  # s: estimates further apart than this are not interpolated for the crossing time
