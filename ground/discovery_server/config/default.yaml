# cinefleet-discovery-server: the DDS discovery server of a network without multicast (LTE). Every
# process that lists it in dds.discovery_servers announces itself to it alone, and learns from it only the
# endpoints it matches: far less discovery traffic on the link than announcements to every peer.
discovery_server:
  id: 0                   # its entry in dds.discovery_servers (its ADDRESS:PORT and GUID prefix)
  summary_period: 30.0    # wall s between "N participants: ..." lines in its log
