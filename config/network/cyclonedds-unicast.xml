<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot Cyclone DDS 0.10, network variant "unicast": discovery by unicast to a fixed peer list, no multicast, one
  interface. Edit the marked places for your network (docs/deploy.md):
    (1) NetworkInterface: the interface Poinsot's traffic uses on this host (name="..." or address="...");
    (2) Peers: every host that runs a Poinsot process (this one included);
    (3) MaxAutoParticipantIndex: at least the number of Poinsot processes on the busiest host, minus one (Cyclone
        probes the unicast discovery ports of indices 0..MaxAutoParticipantIndex on every peer).
  The addresses below (198.18.0.1 planner, .2 sim, .3 monitor, .4 test harness; interface eth0) are the example of
  docs/deploy.md and the hosts of the multi-host tests (tests/multihost). Per-topic QoS is applied in code.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0" />                          <!-- (1) -->
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>8</MaxAutoParticipantIndex>        <!-- (3) -->
      <Peers>                                                     <!-- (2) -->
        <Peer address="198.18.0.1" />
        <Peer address="198.18.0.2" />
        <Peer address="198.18.0.3" />
        <Peer address="198.18.0.4" />
      </Peers>
    </Discovery>
    <Internal>
      <!-- Both as in config/cyclonedds.xml, which says why: the planner's acknowledgements under a steady stream,
           and Fast DDS peers miss Cyclone's deletions without key hashes. -->
      <HeartbeatInterval>100 us</HeartbeatInterval>
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
