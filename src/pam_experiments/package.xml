<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pam_experiments</name>
  <version>0.1.0</version>
  <description>Experiments of the PAM positioning graph: the paper's protocol runners, the offline kernels and the design procedure on the simulator, analysis of the bags (Table 2, residual vibration, Fig. 14-18), the benchmarks and the simulated graph's launch file.</description>
  <maintainer email="maintainers@pam-positioning.org">PAM positioning maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>pam_msgs</exec_depend>
  <exec_depend>pam_common</exec_depend>
  <exec_depend>pam_sim</exec_depend>
  <exec_depend>pam_controller</exec_depend>
  <exec_depend>pam_driver</exec_depend>
  <exec_depend>pam_emulator</exec_depend>
  <exec_depend>pam_recording</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- pip only (no rosdep key): numba, rosbags, dask, distributed; see docs/architecture.md, a full ROS 2 install -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
