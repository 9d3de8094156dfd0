<?xml version="1.0" encoding="UTF-8"?>
<!-- groove's several-computer DDS profiles for networks without (reliable) multicast: discovery
     goes through two fast-discovery-server processes, a primary and a backup, and data goes
     directly between the participants over UDPv4 (shared memory between processes of the same
     computer). No participant sends multicast.
       groove_ds_client        every groove process (CLIENT: learns only the endpoints it matches)
       groove_ds_super_client  groove-topic list / echo / hz (SUPER_CLIENT: learns every endpoint)
     The servers, started on two computers (deploy/systemd/groove-discovery-server.service):
       primary  fast-discovery-server -i 0 -l 10.77.0.1 -p 11811   (locomotion computer)
       backup   fast-discovery-server -i 1 -l 10.77.0.2 -p 11811   (planning computer)
     Server id N has the GUID prefix 44.53.<N in hex>.5f.45.50.52.4f.53.49.4d.41. Every client lists
     both servers and registers with both, so either one alone keeps discovery going; endpoints that
     are already matched keep exchanging data when both are down.
     Other addresses: change the <address> elements below for the robot's network, or keep the
     groove_lan profile of lan.xml and set ROS_DISCOVERY_SERVER="PRIMARY:11811;BACKUP:11811"
     (Fast DDS then turns its Simple-discovery participants into clients of those servers; add
     ROS_SUPER_CLIENT=TRUE for the topic tools). docs/deployment.md has the recipe.
     Bind to the robot's interface with GROOVE_DDS_INTERFACE (or the dds-interface option), as with
     groove_lan. -->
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

  <participant profile_name="groove_ds_client" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <discoveryProtocol>CLIENT</discoveryProtocol>
          <discoveryServersList>
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator><udpv4><address>10.77.0.1</address><port>11811</port></udpv4></locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
            <RemoteServer prefix="44.53.01.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator><udpv4><address>10.77.0.2</address><port>11811</port></udpv4></locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
        </discovery_config>
      </builtin>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lan</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>

  <participant profile_name="groove_ds_super_client">
    <rtps>
      <builtin>
        <discovery_config>
          <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
          <discoveryServersList>
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator><udpv4><address>10.77.0.1</address><port>11811</port></udpv4></locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
            <RemoteServer prefix="44.53.01.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator><udpv4><address>10.77.0.2</address><port>11811</port></udpv4></locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
        </discovery_config>
      </builtin>
      <userTransports>
        <transport_id>groove_shm</transport_id>
        <transport_id>groove_udp_lan</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
