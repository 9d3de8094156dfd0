<?xml version="1.0" encoding="UTF-8"?>
<!-- The fault tests' DDS profile: deploy/dds/localhost.xml's groove_udp_loopback (UDPv4 on
     127.0.0.1, nothing leaves the machine) with a 2 s participant lease instead of Fast DDS's
     20 s, so that the survivors of a SIGKILL see the dead process's endpoints unmatched within
     seconds (a killed process never says goodbye).
     No shared memory: a SIGKILLed process leaves its shared-memory ports behind, and Fast DDS 2.9
     resets such a port ("Port N Zombie. Reset the port") when a new participant takes the same
     one, which the restarted process usually does, while the survivors keep writing into the
     removed segment they still have open: the restarted process is never discovered (seen in
     faults_kill_bridge in 2 of 4 runs beside other tests, 22 Dec 2026; eProsima/Fast-DDS pull
     requests 4728 and 4737 describe that reset). docs/deployment.md says what it means on the
     robot. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>groove_udp_lo</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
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
        <transport_id>groove_udp_lo</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
