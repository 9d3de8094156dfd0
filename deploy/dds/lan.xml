<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's several-computer DDS profile: Simple discovery (SPDP multicast) and data over UDPv4
     on the robot's LAN, plus shared memory between processes of the same computer.
       groove_lan   UDPv4 on every interface + SHM
     Use it only on the robot's own network (or inside network namespaces in tests); it multicasts
     discovery out of every non-loopback interface. -->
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
</profiles>
