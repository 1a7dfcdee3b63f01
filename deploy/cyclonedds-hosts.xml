<?xml version="1.0" encoding="UTF-8"?>
<!-- Template for running vbrl over several hosts: copy it, put the network interface of
     this host in NetworkInterface and one Peer per host taking part (the server's and every
     agent host's address; add a Peer line for each further agent host), then start every
     vbrl process with CYCLONEDDS_URI=file:///path/to/your-copy.xml and the same domain id
     (dash dash domain). Multicast is off so the peer list alone decides who talks to whom;
     tests/multi_host.sh runs exactly this between three network namespaces. -->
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
        <Peer address="@AGENT_HOST_1_ADDRESS@"/>
        <Peer address="@AGENT_HOST_2_ADDRESS@"/>
      </Peers>
      <!-- The participant lease (docs/PROTOCOL.md, "Leases"): a host not heard from for 3 s
           is declared gone by the others, its readers and writers unmatched, and the server
           frees its agents' records. Cyclone's default is 10 s; 3 s bounds how long a dead or
           cut-off host holds records and replies, while still spanning several of the
           participant announcements Cyclone sends within each lease on a loaded host.
           Every host must use the same value: a host is judged by the lease it announces. -->
      <LeaseDuration>3s</LeaseDuration>
    </Discovery>
    <Internal>
      <!-- As in cyclonedds-loopback.xml: qserver's answers to one agent process, and a
           fleet's reports, go out as one packet per burst instead of one per sample. -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
