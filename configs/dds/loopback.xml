<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS profile for running the whole tvmpc stack on one machine (tests, simulation).
  Selected with CYCLONEDDS_URI=file://<repo>/configs/dds/loopback.xml; every tvmpc service sets
  this default itself when CYCLONEDDS_URI is unset (docs/architecture.md, "DDS layer").

  Why each setting (measured on Debian 12, Cyclone 0.10.2):
  - `lo` has no multicast, so discovery is unicast to the peer 127.0.0.1. AllowMulticast=false
    without a Peers list breaks discovery entirely.
  - Unicast discovery probes one port per participant index; Cyclone's default allows only 10
    participants per domain on a host. A full stack plus probes and tests needs more, hence
    MaxAutoParticipantIndex 60 (discovery sends to 61 ports per peer, cheap on loopback).
  - The interface is always named: without it Cyclone may pick a non-loopback interface.
-->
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
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
