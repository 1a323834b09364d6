<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS (rmw_fastrtps_cpp) profile for a real-time graph: the middleware's
  receiving threads of both transports (dds.shm.<port>, dds.udp.<port>) under
  SCHED_FIFO priority 49, one below the loop threads' 50 (pam_common.realtime),
  so that a sample or a command is taken off the transport before the recorder
  or a GUI runs. Opt in per process, for the loop's processes only (sim_node or
  driver_node, controller_node; not the recorder, whose intake thread would then
  fall behind its own receiving threads):

    FASTRTPS_DEFAULT_PROFILES_FILE=$(pwd)/config/fastdds_realtime.xml ros2 run ...

  Needs the rtprio limit the loop threads need (docs/realtime.md); where the OS
  refuses, Fast DDS logs it and the threads run with normal scheduling.
  Measured: docs/realtime.md, "What limits the external loop at 1 kHz".
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>pam_shm_realtime</transport_id>
      <type>SHM</type>
      <default_reception_threads>
        <scheduling_policy>1</scheduling_policy>
        <priority>49</priority>
      </default_reception_threads>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>pam_udp_realtime</transport_id>
      <type>UDPv4</type>
      <default_reception_threads>
        <scheduling_policy>1</scheduling_policy>
        <priority>49</priority>
      </default_reception_threads>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="pam_realtime_participant" is_default_profile="true">
    <rtps>
      <!-- the builtin transports (SHM and UDPv4) replaced by the same two, configured -->
      <userTransports>
        <transport_id>pam_shm_realtime</transport_id>
        <transport_id>pam_udp_realtime</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
