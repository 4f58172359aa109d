<?xml version="1.0"?>
<robot name="three_joints">
  <link name="base_link"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="tool0"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="l1"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.425 0 0" rpy="0.5235987756 0 -0.7853981634"/>
    <axis xyz="0.7071067811865476 0 0.7071067811865476"/>
    <limit lower="0" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="l3"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5708 0 0"/>
  </joint>
</robot>
