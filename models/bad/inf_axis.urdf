<?xml version="1.0" encoding="UTF-8"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="j0" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 inf 1"/> <!-- ← -->
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j1" type="prismatic">
    <parent link="arm"/>
    <child link="tool"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
