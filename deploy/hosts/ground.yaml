# The ground station of the three-host deployment in docs/deployment.md: 192.0.2.1 on the LTE network,
# the drones 192.0.2.11 and 192.0.2.12 (documentation addresses: put your own). What differs per host
# only; `cinefleet run --host ground --host-file deploy/hosts/ground.yaml` routes each section to the
# processes that read it.
dds:
  profiles_file: ../qos/lte.xml                  # relative to this file
  # No multicast on LTE: every process announces itself to the ground's discovery server only (about a
  # tenth of the traffic of unicast announcements to every peer, dds.initial_peers).
  discovery_servers: ["192.0.2.1:11811"]
discovery_server:
  id: 0                                          # this host runs it: cinefleet-discovery-server
mission_controller:
  # The director's events are sent 0.4 s before they take effect: the link's 50 +- 20 ms and one
  # repair of a lost sample (heartbeat 250 ms) fit in it, so both drones start their shots together.
  event_lead: 0.4
  # The events the mission times (expected_at) are known in advance: 2 s ahead outlasts several lost
  # repairs (the CI once saw a drone get START_RACE 0.26 s after its time with a 0.4 s lead: two rounds).
  scheduled_event_lead: 2.0
  # A controller restarted mid-mission listens this long at most before it takes the mission up: on LTE
  # the drones' statuses and plans need discovery through the server first.
  adopt_window: 6.0
dashboard:
  # The director's page for the crew's laptops on the ground's network: beyond loopback only with the
  # token it prints once (docs/dashboard.md). Map tiles of the field, made before the shoot: a Z/X/Y
  # folder or an .mbtiles file; "" draws the mission in local metres.
  bind: 0.0.0.0
  port: 8080
  tiles: ""
