<?xml version="1.0" encoding="utf-8"?>
<!-- Written by nutarm (Robot.to_urdf). Tool frame: link "tool". -->
<robot name="nut_arm">
  <link name="link0"/>
  <joint name="base_yaw" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5533430342749532" upper="1.5707963267948966" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="link2"/>
  <joint name="boom_extension" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="1.1 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="elbow_pitch" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="1.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.12413936106985" upper="3.12413936106985" effort="1.7976931348623157e308" velocity="1.7976931348623157e308"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link4"/>
    <child link="tool"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
