<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pam_driver</name>
  <version>0.1.0</version>
  <description>The rig driver: the I/O board protocol, unit conversions, a serial backend, the driver node that owns the rig's safety, and a board emulator backed by pam_sim for hardware-in-the-loop tests.</description>
  <maintainer email="maintainers@pam-positioning.org">PAM positioning maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>pam_msgs</exec_depend>
  <exec_depend>pam_common</exec_depend>
  <exec_depend>python3-serial</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- nothing of the simulator: the board emulator is pam_emulator, which depends on this -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
