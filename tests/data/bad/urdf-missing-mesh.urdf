<?xml version="1.0"?>
<!-- A link whose mesh is not there: refused at the mesh's line, saying where Kinelab looked. -->
<robot name="missing-mesh">
  <link name="base"/>
  <link name="arm"><visual><geometry><mesh filename="package://arm_description/meshes/arm.stl"/></geometry></visual></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
