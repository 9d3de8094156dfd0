<?xml version="1.0" encoding="UTF-8"?>
<!-- The fault tests' DDS profile: deploy/dds/localhost.xml's groove_localhost (shared memory +
     UDPv4 on 127.0.0.1, nothing leaves the machine) with a 2 s participant lease instead of Fast
     DDS's 20 s, so that the survivors of a SIGKILL see the dead process's endpoints unmatched
     within seconds (a killed process never says goodbye). -->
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

  <participant profile_name="groove_faults" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>2</sec></leaseDuration>
          <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
        </discovery_config>
      </builtin>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lo</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
