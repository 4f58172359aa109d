<?xml version="1.0"?>
<robot name="gripper_mimic">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="finger" type="revolute">
    <parent link="base"/>
    <child link="a"/>
    <origin xyz="0.1 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="finger_tip" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.8" effort="1" velocity="1"/>
    <mimic joint="finger" multiplier="-0.5" offset="0.1"/>
  </joint>
  <transmission name="t"><joint name="finger"/></transmission>
</robot>
