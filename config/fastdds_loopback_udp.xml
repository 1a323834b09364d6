<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS (rmw_fastrtps_cpp) profile: UDP over the loopback interface only, no
  shared memory. A participant joining the graph (pam, a recorder, a GUI) then
  cannot hold the loop's traffic for 333 ms: Fast DDS 2.14 opens a new
  participant's shared-memory port with a health check that the transport's
  sends wait for (eProsima/Fast-DDS#6535; docs/realtime.md, "A participant
  joining"). The price: the answers of the external loop come later (median
  +50 us, p99 about 1.6x here). Opt in for every process of the graph, with
  the discovery range left to the middleware (with LOCALHOST rmw_fastrtps adds
  its own shared-memory transport):

    export ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT
    export FASTRTPS_DEFAULT_PROFILES_FILE=$(pwd)/config/fastdds_loopback_udp.xml
    source env.sh    # keeps both

  Only processes on this machine take part (the interface is 127.0.0.1).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>pam_udp_loopback</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="pam_loopback_udp_participant" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>pam_udp_loopback</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
