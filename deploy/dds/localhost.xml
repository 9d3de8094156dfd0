<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's one-computer DDS profiles. Every test, benchmark and the demo uses one of these:
     no packet leaves the machine (UDPv4 is bound to 127.0.0.1; shared memory stays local).
       groove_localhost      shared memory + UDPv4 loopback (the default everywhere)
       groove_shm            shared memory only
       groove_udp_loopback   UDPv4 on 127.0.0.1 only
       groove_localhost_secure  groove_localhost with discovery on one unicast port, for DDS
                                Security (see the profile)
     Select with GROOVE_DDS_PROFILE=<name> or --dds-profile <name>. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>groove_udp_lo</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
    </transport_descriptor>
    <!-- groove_udp_lo whose initial peers (127.0.0.1 without a port) cover the well-known
         discovery ports of participant ids 0-15, i.e. up to 16 participants on this computer. -->
    <transport_descriptor>
      <transport_id>groove_udp_lo_peers</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      <maxInitialPeersRange>16</maxInitialPeersRange>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>groove_shm</transport_id>
      <type>SHM</type>
    </transport_descriptor>
  </transport_descriptors>

  <participant profile_name="groove_localhost" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lo</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <participant profile_name="groove_shm">
    <rtps>
      <userTransports><transport_id>groove_shm</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <participant profile_name="groove_udp_loopback">
    <rtps>
      <userTransports><transport_id>groove_udp_lo</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <!-- DDS Security (deploy/security/make-pki.sh) on one computer. Fast DDS 2.9 hands the data of
       a newly discovered participant to the security handshake by reference, with the discovery
       mutex released: when a participant learns about several others at once on different receive
       threads (up to four with groove_localhost: shared memory and UDP, multicast and unicast), the
       next announcement overwrites that data mid-handshake, and the handshake endpoint of one peer
       is matched with another peer's locators. That peer never gets a handshake message, the pair
       never authenticates and never matches, and nothing is logged (fixed upstream after 2.9:
       eProsima/Fast-DDS pull requests 4188 and 4220). Here every participant receives discovery
       and the handshake on one unicast UDP port, so one receive thread handles the announcements
       one after the other; peers are found through the initial-peers ports instead of multicast.
       Data goes over shared memory or UDP as with groove_localhost. -->
  <participant profile_name="groove_localhost_secure">
    <rtps>
      <builtin>
        <metatrafficUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </metatrafficUnicastLocatorList>
        <initialPeersList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </initialPeersList>
      </builtin>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lo_peers</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
