<?xml version="1.0" encoding="UTF-8"?>
<!-- The fault tests' DDS profiles: deploy/dds/localhost.xml's groove_localhost (shared memory +
     UDPv4 on 127.0.0.1, nothing leaves the machine) with a 2 s participant lease instead of Fast
     DDS's 20 s, so that the survivors of a SIGKILL see the dead process's endpoints unmatched
     within seconds (a killed process never says goodbye).
     groove_faults_udp, the same on UDPv4 only, is badinput_every_input's and the restarted
     bridge's (faults_kill_bridge):
     a SIGKILLed process leaves its shared-memory ports behind, and Fast DDS 2.9 resets such a port
     ("Port N Zombie. Reset the port") when a new participant takes it, while the survivors keep
     writing into the removed segment they still have open. A bridge restarted on shared memory
     was then never discovered in 2 of 5 runs beside other tests (22 Dec 2026); eProsima/Fast-DDS
     pull requests 4728 and 4737 describe that reset. docs/deployment.md, "After a crash".
     Everything on UDP instead made the bridge that runs free after the wbc's death (no command
     writer matched) vanish for the others in 2 of 4 runs of faults_kill_wbc. -->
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

  <participant profile_name="groove_faults_udp">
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
