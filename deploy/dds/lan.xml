<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's several-computer DDS profiles: Simple discovery and data over UDPv4 on the robot's
     LAN, plus shared memory between processes of the same computer.
       groove_lan       SPDP multicast, UDPv4 on every interface + SHM
       groove_lan_udp   UDPv4 only, discovery over unicast to the robot's computers: for DDS
                        Security across computers (see the profile)
     Use them only on the robot's own network (or inside network namespaces in tests); they send
     discovery out of every non-loopback interface unless bound to one (GROOVE_DDS_INTERFACE). -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>groove_udp_lan</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
    <!-- groove_udp_lan whose initial peers (addresses without a port) cover the well-known
         discovery ports of participant ids 0-15 on each computer. -->
    <transport_descriptor>
      <transport_id>groove_udp_lan_peers</transport_id>
      <type>UDPv4</type>
      <maxInitialPeersRange>16</maxInitialPeersRange>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>groove_shm</transport_id>
      <type>SHM</type>
    </transport_descriptor>
  </transport_descriptors>

  <participant profile_name="groove_lan" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lan</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <!-- DDS Security across computers. Fast DDS 2.9 hands the participant data of a newly
       discovered participant to the security handshake by reference while the discovery mutex is
       released, so a participant that learns about several others at once on different receive
       threads (multicast and unicast, shared memory and UDP) can match one peer's handshake
       endpoint with another peer's locators: that pair never authenticates and never matches, and
       nothing is logged (fixed upstream after 2.9: eProsima/Fast-DDS pull requests 4188 and 4220;
       groove_localhost_secure in localhost.xml is the one-computer counterpart). Here every
       participant receives discovery and the handshake on one unicast port of its computer's
       address (the interface GROOVE_DDS_INTERFACE binds), one receive thread; data goes over UDP
       only, as the split runs under security were measured with (docs/deployment.md). Peers are
       found through the initial peers, the robot's computers of docs/deployment.md (locomotion
       10.77.0.1, planning 10.77.0.2, state 10.77.0.3): change them for another network. -->
  <participant profile_name="groove_lan_udp">
    <rtps>
      <builtin>
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>0.0.0.0</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList>
          <locator><udpv4><address>10.77.0.1</address></udpv4></locator>
          <locator><udpv4><address>10.77.0.2</address></udpv4></locator>
          <locator><udpv4><address>10.77.0.3</address></udpv4></locator>
        </initialPeersList>
      </builtin>
      <userTransports><transport_id>groove_udp_lan_peers</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
