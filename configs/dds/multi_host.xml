<?xml version="1.0" encoding="UTF-8"?>
<!--
  TEMPLATE: Cyclone DDS profile for a stack spread over several hosts (e.g. the robot's
  computer running the hardware bridge and WBC, a laptop running commander and recorder).
  Copy it, then edit the two marked places:
    1. NetworkInterface name: the interface that connects the hosts (e.g. eth0, enp3s0).
    2. Peers: one Peer per host of the composition (unicast discovery works through switches
       that filter multicast). If the network carries multicast reliably you may instead set
       AllowMulticast to "spdp" or "true" and drop the Peers list.
  Select it on every host with CYCLONEDDS_URI=file:///path/to/your_copy.xml; all hosts must use
  the same --domain.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>  <!-- 1. EDIT: interface facing the other hosts -->
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- 1 kHz low_state / low_cmd are small; keep datagrams below the usual MTU. -->
      <MaxMessageSize>1400B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <!-- 2. EDIT: every host of the composition, including this one -->
        <Peer address="192.168.1.10"/>
        <Peer address="192.168.1.11"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
