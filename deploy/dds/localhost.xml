<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's one-computer DDS profiles. Every test, benchmark and the demo uses one of these:
     no packet leaves the machine (UDPv4 is bound to 127.0.0.1; shared memory stays local).
       groove_localhost      shared memory + UDPv4 loopback (the default everywhere)
       groove_shm            shared memory only
       groove_udp_loopback   UDPv4 on 127.0.0.1 only
     Select with GROOVE_DDS_PROFILE=<name> or --dds-profile <name>. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>groove_udp_lo</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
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
</profiles>
