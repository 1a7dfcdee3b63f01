<?xml version="1.0" encoding="UTF-8"?>
<!-- Template for running vbrl over several hosts: copy it, put the network interface of
     this host in NetworkInterface and one Peer per host taking part (the server's and every
     agent host's address), then start every vbrl process with
     CYCLONEDDS_URI=file:///path/to/your-copy.xml and the same domain id (dash dash domain).
     Multicast is off so the peer list alone decides who talks to whom;
     tests/multi_host.sh runs exactly this between two network namespaces. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="@INTERFACE@"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>200</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="@SERVER_ADDRESS@"/>
        <Peer address="@AGENT_ADDRESS@"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- As in cyclonedds-loopback.xml: qserver's answers to one agent process, and a
           fleet's reports, go out as one packet per burst instead of one per sample. -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
