<?xml version="1.0"?>
<robot name="mimic">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="a"/><limit lower="-1" upper="1"/></joint>
  <joint name="b" type="revolute">
    <parent link="a"/><child link="b"/>
    <limit lower="-1" upper="1"/>
    <mimic joint="a" multiplier="1"/>
  </joint>
</robot>
