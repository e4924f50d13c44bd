<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot Cyclone DDS 0.10 configuration: loopback-only discovery. Passed to dds_create_domain() by the transport
  before any participant exists (or used through CYCLONEDDS_URI when the user sets it). Per-topic QoS is applied in
  code from the topic table (transport/src/topics.cpp); Cyclone's XML has no endpoint QoS.
  - lo only, no multicast: nothing leaves the host.
  - Unicast peer 127.0.0.1 with automatic participant indices up to 40: room for >= 32 participants per domain and
    host (Cyclone probes the unicast discovery ports of indices 0..MaxAutoParticipantIndex on its peers).
  - HeartbeatInterval 100 us (default 100 ms): a keep-last writer (every Poinsot writer) asks its readers for an
    acknowledgement only when it writes after a pause of 0.8 heartbeat intervals (or on a periodic heartbeat, which
    every write postpones), and it frees an unregistered instance's last sample only once they acknowledged it.
    With 100 ms, a planner answering a steady stream (a fleet, one live ground
    station at >= 12 requests/s) never paused that long and kept every status it ever retired (3 kB per request);
    1 ms still left it unacknowledged at 1,000 requests/s. Periodic heartbeats keep their floor (minsched 20 ms),
    so an idle writer sends none once acknowledged; readers answer at most once per AckDelay (10 ms).
    docs/planner.md "Limits".
  - GenerateKeyhash true: every keyed sample carries its key hash in the inline QoS. Without it, the discovery
    messages that announce a deleted reader, writer or participant carry the key only as a 28-byte serialized
    key, which Fast DDS 2.9 ignores (it takes key-only payloads of at most 16 bytes). A Fast DDS planner then
    kept every Cyclone requester that had exited matched until its 10 s lease expired, sent it every status
    meanwhile and could not retire them: back-to-back bursts from successive requesters fell from ~5,900 to
    ~200 answers/s, and the planner's event thread once spun on the unacknowledged history for minutes
    (docs/transport.md).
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
    <Internal>
      <HeartbeatInterval>100 us</HeartbeatInterval>
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
