<?xml version="1.0" encoding="UTF-8"?>
<!-- vbrl's default Cyclone DDS configuration: loopback only, no multicast, one unicast peer.
     Every vbrl binary uses it when CYCLONEDDS_URI is unset, so a single-machine run never
     leaves the host. For several hosts, see README "Many hosts". -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>200</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- Writes are queued per writer until dds_write_flush: vbrl's Writer::write flushes
           at once, write_batched + flush sends a burst (qserver's answers to one agent
           process, a fleet's reports) in one packet instead of one sendmsg per sample. -->
      <WriteBatch>true</WriteBatch>
      <!-- A raw camera image (sensor_msgs/Image, 320 x 240 bgr8: 230 kB in some 16
           datagrams) fills the 1 MiB Cyclone asks for by default in a few frames; on a busy
           machine the receive thread falls that far behind and the kernel drops datagrams,
           each losing its whole best-effort frame. Up to 8 MiB (what the kernel allows,
           net.core.rmem_max) holds a third of a second of frames at 120 frames/s; never
           less than the default. -->
      <SocketReceiveBufferSize min="default" max="8MiB"/>
    </Internal>
  </Domain>
</CycloneDDS>
