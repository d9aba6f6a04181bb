# Keys every component has (the component kit's defaults); each component adds its own.
log:
  level: info            # trace | debug | info | warn | error
dds:
  profiles_file: ""      # QoS profiles XML; empty = the built-in deploy/qos/loopback.xml
  participant_profile: cinefleet_participant
  initial_peers: []      # IPv4 addresses of the other hosts, for discovery without multicast (deploy/hosts/)
  discovery_servers: []  # "ADDRESS:PORT" of discovery servers (position = server id); empty: SIMPLE discovery
  security:
    dir: ""              # DDS Security: the PKI folder (deploy/security/make-pki.sh); empty = no security
    identity: ""         # this host's name in it (ground, drone1, ...): its certificate, key, permissions
