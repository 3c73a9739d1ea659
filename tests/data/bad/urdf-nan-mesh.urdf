<?xml version="1.0"?>
<!-- A link whose binary STL has a NaN corner: refused naming the mesh file and the triangle. -->
<robot name="nan-mesh">
  <link name="base"/>
  <link name="arm"><visual><geometry><mesh filename="mesh-nan-corner.stl"/></geometry></visual></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
