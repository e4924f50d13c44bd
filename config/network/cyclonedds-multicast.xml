<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot Cyclone DDS 0.10, network variant "multicast": standard discovery by multicast on one interface. Edit
  (1) NetworkInterface: the interface Poinsot uses on this host (name="..." or address="..."). Every host on that
  link running the same domain id is found; nothing to list. Per-topic QoS is applied in code.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0" />                          <!-- (1) -->
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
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
