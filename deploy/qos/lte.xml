<?xml version="1.0" encoding="UTF-8"?>
<!-- QoS profiles for hosts linked by LTE: ~50 ms one way, +-20 ms jitter, 1-5 % loss, a few Mbit/s, and
     no multicast from the carrier. Same profile names as loopback.xml (the names are spelled in
     components/include/cf/components/topic_table.hpp). The host files (deploy/hosts/*.yaml) name this
     file and add the other hosts as initial peers (dds.initial_peers).

     Why these values:
     - UDP only. Shared memory would carry intra-host traffic invisibly and, on hosts emulated in network
       namespaces of one machine, would bypass the link altogether.
     - maxMessageSize 1400: under the LTE MTU, so a large sample (a plan) is cut into RTPS fragments that
       are repaired one by one, instead of IP fragments where one lost fragment loses the datagram.
     - maxInitialPeersRange 8: unicast announcements go to 8 participant ports of every peer host (a drone
       host runs 6 processes). Every port is one datagram per announcement, so the range is kept small.
     - Discovery: announcements every 3 s and a 30 s lease. The lease must outlast a link outage plus
       one announcement period: with the discovery server, a client whose lease expires during an outage
       is announced as gone to every other client, its own host's processes included, and they unmatch
       it even though they still hear it directly (a 15 s lease did exactly that to a drone's vehicle
       layer after a 10 s outage). The mission does not wait for DDS to notice a dead host: schedulers
       report every 0.5 s and the ground gives a drone up after 1.5 s.
       Five initial announcements 200 ms apart, so start-up does not wait 3 s for one lost datagram.
     - Reliable state (plans, events, statuses): heartbeats every 250 ms while a sample is unacknowledged,
       about 2.5 round trips, so a lost event is repaired within ~0.35 s. The mission controller's
       event_lead (0.4 s in the host files; 2 s for the events the mission times) covers that, and the drones start their shots together.
       KEEP_LAST 1 per instance, so a repair never resends more than the latest state.
     - Commands (alarms, event requests): KEEP_LAST 16, volatile, same heartbeat.
     - Telemetry: best effort, depth 1: a lost sample is replaced by the next (10 Hz), never resent.
     - No DDS deadline QoS: telemetry topics are silent by design between episodes (conflict warnings), and
       the components already time out on their own (collision_avoidance.neighbour_timeout,
       mission_controller.drone_timeout, scheduler.contingency.link_timeout).
     - On-board streams keep the loopback values: they stay on their drone (per-drone partitions). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_lte</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxMessageSize>1400</maxMessageSize>
        <maxInitialPeersRange>8</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="cinefleet_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>30</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
            <initialAnnouncements><count>5</count><period><nanosec>200000000</nanosec></period></initialAnnouncements>
          </discovery_config>
        </builtin>
        <userTransports><transport_id>udp_lte</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <data_writer profile_name="mission_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>2000</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>250000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mission_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>2000</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>250000000</nanosec></heartbeatPeriod></times>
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
      <times><heartbeatPeriod><sec>0</sec><nanosec>250000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="order">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>2048</max_samples><max_instances>128</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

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
