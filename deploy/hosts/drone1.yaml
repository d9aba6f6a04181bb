# Drone 1 of the three-host deployment in docs/deployment.md: 192.0.2.11 on the LTE network.
# `cinefleet run --host drone1 --host-file deploy/hosts/drone1.yaml`.
dds:
  profiles_file: ../qos/lte.xml
  discovery_servers: ["192.0.2.1:11811"]         # the ground's
launch:
  # The companion computer runs the drone's stack in one process (ADR 0010). To debug one component in a
  # process of its own: apart: [shot-executor] (or `cinefleet run ... --apart shot-executor`).
  layout: per-drone
