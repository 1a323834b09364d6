<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>pam_emulator</name>
  <version>0.1.0</version>
  <description>board_emulator: the rig's I/O board (pam_driver's board protocol) on a pseudo-terminal, backed by the pam_sim model, with fault injection over a control socket. A development tool: a rig install needs none of it.</description>
  <maintainer email="maintainers@pam-positioning.org">PAM positioning maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>pam_common</exec_depend>
  <exec_depend>pam_driver</exec_depend>
  <exec_depend>pam_sim</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
