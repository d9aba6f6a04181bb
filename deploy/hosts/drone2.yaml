# Drone 2 of the three-host deployment in docs/deployment.md: 192.0.2.12 on the LTE network.
# `cinefleet run --host drone2 --host-file deploy/hosts/drone2.yaml`.
dds:
  profiles_file: ../qos/lte.xml
  discovery_servers: ["192.0.2.1:11811"]         # the ground's
launch:
  # The companion computer runs the drone's stack in one process (ADR 0010). To debug one component in a
  # process of its own: apart: [shot-executor] (or `cinefleet run ... --apart shot-executor`).
  layout: per-drone
