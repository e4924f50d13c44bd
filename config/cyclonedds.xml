<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot Cyclone DDS 0.10 configuration: loopback-only discovery. Passed to dds_create_domain() by the transport
  before any participant exists (or used through CYCLONEDDS_URI when the user sets it). Per-topic QoS is applied in
  code from the topic table (transport/src/topics.cpp); Cyclone's XML has no endpoint QoS.
  - lo only, no multicast: nothing leaves the host.
  - Unicast peer 127.0.0.1 with automatic participant indices up to 40: room for >= 32 participants per domain and
    host (Cyclone probes the unicast discovery ports of indices 0..MaxAutoParticipantIndex on its peers).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
