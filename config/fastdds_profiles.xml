<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot Fast DDS 2.9 profiles: loopback-only discovery and the per-topic QoS of docs/transport.md.
  Loaded by the transport before any participant is created (explicitly, or through FASTRTPS_DEFAULT_PROFILES_FILE
  when the user sets it). The endpoint profiles must match transport/src/topics.cpp: tests/transport checks them.
  - UDPv4 only on 127.0.0.1 (interfaceWhiteList) plus shared memory; no builtin transports, so nothing leaves the host.
  - maxInitialPeersRange 32: with the default (4) only 4 participants on one host find each other.
  - Unicast discovery to 127.0.0.1 only (no multicast): Cyclone peers found in ~0.25 s instead of 6-7 s.
  - Reliable heartbeat 100 ms: with the 3 s default, acknowledgements from Cyclone readers time out. 10 ms for the
    transient-local statuses and profiles: a Cyclone reader that joins late is sent the history only as it asks for
    it, at most 256 sequence numbers an acknack, one acknack per heartbeat. At 100 ms a requester that joined a
    planner holding 2,000 statuses got its first answer after ~3 s (a burst from it ran at ~600 answers/s against
    ~14,000 from the first requester); at 10 ms, ~4,000/s including that wait. An acknowledged writer sends no
    periodic heartbeat, so an idle planner costs nothing more.
  - Resource limits 0 = unlimited: Fast's default of 10 instances would break the per-request instances.
  - Shared memory 4 MiB a segment, 4096 descriptors a port queue, UDP socket buffers 4 MiB (default 512 KiB, 512,
    and the kernel's 208 KiB): a burst of 2,000 requests makes 6,000 samples (accepted, profile, answer) from one
    writer in ~0.1 s; with the defaults the queues overflowed, the dropped samples waited for the next 100 ms
    heartbeat to be repaired, and the burst ran at ~3,000-4,500 answers/s against ~6,000-9,000 with these
    (bench/RESULTS.md, Bus). The kernel caps the socket buffers at net.core.[rw]mem_max.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>poinsot_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>poinsot_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
        <port_queue_capacity>4096</port_queue_capacity>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="poinsot_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>poinsot_shm</transport_id>
          <transport_id>poinsot_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <!-- Announce every 1 s (default 3 s): a peer whose first announcements were missed is found within ~1 s. -->
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="poinsot.maneuver_request.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.maneuver_request.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.maneuver_status.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.maneuver_status.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.reference_profile.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.reference_profile.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.attitude_telemetry.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>1</sec><nanosec>0</nanosec></period></deadline>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.attitude_telemetry.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>1</sec><nanosec>0</nanosec></period></deadline>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.heartbeat.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>2</sec><nanosec>0</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>3</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>1</sec><nanosec>0</nanosec></announcement_period></liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.heartbeat.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>2</sec><nanosec>0</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>3</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>1</sec><nanosec>0</nanosec></announcement_period></liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.maneuver_command.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.maneuver_command.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.clock.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.clock.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <data_writer profile_name="poinsot.event.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>

    <data_reader profile_name="poinsot.event.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
