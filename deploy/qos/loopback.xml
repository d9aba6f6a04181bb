<?xml version="1.0" encoding="UTF-8"?>
<!-- QoS profiles for one host over loopback (the simulator run). The profile names are the ones named in
     components/include/cf/components/topic_table.hpp; deploy/qos/lte.xml keeps the same names.
     UDP only: no shared-memory segments to leak (fastdds-notes pitfall 12), and tshark sees everything.
     Every keyed profile sets resourceLimitsQos: Fast DDS 2.9 defaults max_instances to 10 and silently
     drops the 11th instance (an 11th drone's telemetry, a plan's 11th action status). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="cinefleet_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <userTransports><transport_id>udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Latest state per key, delivered to late joiners: plans, events, statuses. -->
    <data_writer profile_name="mission_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>2000</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <!-- A lost sample (a loaded host drops loopback datagrams too) waits for the next heartbeat to be
           repaired: Fast DDS's default period, 3 s, could hold an emergency's status back that long. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>200000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mission_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>2000</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- One-shot commands: every one must arrive, none replayed to a late joiner. -->
    <data_writer profile_name="command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <!-- A lost sample (a loaded host drops loopback datagrams too) waits for the next heartbeat to be
           repaired: Fast DDS's default period, 3 s, could hold an emergency's status back that long. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>200000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- The director's orders (cinefleet alarm): every one must arrive, also at a reader that matches
         only after it was written. A fresh `cinefleet alarm` writes once, at once; transient local, its
         writer hands the order to each reader the moment that reader matches (a volatile reader that
         had not yet matched the writer on its own side lost it: fastdds-notes). The history lives as
         long as the writer, so nothing is replayed once the command has ended. -->
    <data_writer profile_name="order">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>200000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="order">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Periodic telemetry that crosses the link: only the newest sample matters. -->
    <data_writer profile_name="telemetry">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>256</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="telemetry">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>256</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- High-rate on-board streams (setpoints, vehicle and gimbal state): never cross the radio link. -->
    <data_writer profile_name="onboard_stream">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>256</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="onboard_stream">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><max_instances>256</max_instances><max_samples_per_instance>4</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Camera images (JPEG, tens of KB, fragmented over UDP): only the newest frame matters, none is
         resent; payloads grow on demand (an unbounded sequence has no useful maximum size). -->
    <data_writer profile_name="image_stream">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>2</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="image_stream">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>2</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- The simulator's ground truth (simulation only, never over the radio link), which a recording must
         hold whole for the report rebuilt from it: reliable, and the last 20 s (50 Hz) kept for a recorder
         that matched after the first samples went out (discovery takes about a second of wall time, four
         of mission time at 4x). -->
    <data_writer profile_name="truth">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>256000</max_samples><max_instances>256</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>1000</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>200000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="truth">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>256000</max_samples><max_instances>256</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>1000</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

  </profiles>
</dds>
