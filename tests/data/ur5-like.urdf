<?xml version="1.0"?>
<!-- A UR5-like arm from Universal Robots' published D-H parameters (d1 = 0.089159, a2 = -0.425,
     a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m; alpha = 90, 0, 0, 90, -90, 0 deg),
     written the ROS way: every joint axis along its frame's y, the frames turned by rpy origins
     (frame i = D-H frame i turned by Rx(90 deg)), a fixed tool joint back to the D-H flange,
     primitive visuals, inertials and collisions (which a kinematics reader skips). For the tests. -->
<robot name="ur5-like">
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <link name="base_link">
    <visual><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.075" length="0.04"/></geometry><material name="dark"/></visual>
    <inertial><mass value="4.0"/><inertia ixx="0.0044" ixy="0" ixz="0" iyy="0.0044" iyz="0" izz="0.0072"/></inertial>
  </link>
  <link name="shoulder_link"><visual><origin xyz="0 0.045 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.15"/></geometry></visual>
    <collision><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision></link>
  <link name="upper_arm_link"><visual><origin xyz="-0.2125 0 0"/><geometry><box size="0.425 0.1 0.1"/></geometry><material name="blue"><color rgba="0.3 0.5 0.8 1"/></material></visual></link>
  <link name="forearm_link"><visual><origin xyz="-0.196 0 0"/><geometry><box size="0.392 0.08 0.08"/></geometry><material name="blue"/></visual></link>
  <link name="wrist_1_link"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <link name="wrist_2_link"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <link name="wrist_3_link"><visual><geometry><cylinder radius="0.04" length="0.03"/></geometry></visual></link>
  <link name="ee_link"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.089159 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.15"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.10915 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.09465 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.2"/>
  </joint>
  <joint name="ee_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="ee_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <transmission name="shoulder_pan_trans"><type>transmission_interface/SimpleTransmission</type></transmission>
  <gazebo reference="base_link"><material>Gazebo/Grey</material></gazebo>
</robot>
