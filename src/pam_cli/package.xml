<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pam_cli</name>
  <version>0.1.0</version>
  <description>pam: one command line for the graph, the stand-in for the ros2 topic/action/service verbs: targets with units, move_to and follow_trajectory goals with progress and the result or the refusal, live state, clear-fault, e-stop, and the emulated board's fault socket. Needs neither the simulator nor the controller package.</description>
  <maintainer email="maintainers@pam-positioning.org">PAM positioning maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>pam_msgs</exec_depend>
  <exec_depend>pam_common</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
