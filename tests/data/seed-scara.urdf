<?xml version="1.0"?>
<!-- The seed SCARA (assets/robots/seed-scara.yaml) as a URDF: a1 = a2 = 0.5 m, every axis along z,
     the quill d3 rising with its joint, the tool's z axis pointing down. Written by hand for the tests. -->
<robot name="seed-scara-urdf">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="quill"/>
  <link name="wrist"/>
  <link name="tool"/>
  <joint name="q1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="10" velocity="1"/>
  </joint>
  <joint name="q2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="0.7853981633974483" effort="10" velocity="1"/>
  </joint>
  <joint name="d3" type="prismatic">
    <parent link="link2"/><child link="quill"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.25" upper="1.0" effort="10" velocity="1"/>
  </joint>
  <joint name="q4" type="revolute">
    <parent link="quill"/><child link="wrist"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist"/><child link="tool"/>
    <origin rpy="3.141592653589793 0 0"/>
  </joint>
</robot>
