<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pam_recording</name>
  <version>0.1.0</version>
  <description>The recorder of the PAM graph: rosbag2 bags (mcap or sqlite3) of every topic, with the loss of each accounted for, and the rig launch file (driver, controller, recorder). Needs pam_common and pam_msgs only: a rig install records without the simulator.</description>
  <maintainer email="maintainers@pam-positioning.org">PAM positioning maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>pam_msgs</exec_depend>
  <exec_depend>pam_common</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- pip only (no rosdep key): rosbags; see docs/architecture.md -->
  <!-- the rig launch starts these (a rig install has them) -->
  <exec_depend>pam_driver</exec_depend>
  <exec_depend>pam_controller</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
