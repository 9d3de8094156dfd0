<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's several-computer DDS profiles: Simple discovery (SPDP multicast) and data over UDPv4
     on the robot's LAN, plus shared memory between processes of the same computer.
       groove_lan       UDPv4 on every interface + SHM
       groove_lan_udp   UDPv4 only: for DDS Security across computers (see below)
     Use them only on the robot's own network (or inside network namespaces in tests); they
     multicast discovery out of every non-loopback interface unless bound to one
     (GROOVE_DDS_INTERFACE). Under DDS Security the GUID prefix comes from the certificate, so Fast
     DDS 2.9 can no longer tell which participants share a computer, and with SHM in the profile
     the split runs of tests/multiprocess/hosts lost discovery between processes (measured in
     docs/deployment.md); groove_lan_udp has no SHM and ran them through. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>groove_udp_lan</transport_id>
      <type>UDPv4</type>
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

  <participant profile_name="groove_lan_udp">
    <rtps>
      <userTransports><transport_id>groove_udp_lan</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
