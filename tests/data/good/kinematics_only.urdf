<!-- A kinematics-only URDF, as most ros-industrial support packages are: no <inertial>, a
     robot name that is not a C++ identifier, and joint <dynamics>. -->
<robot name="my-arm">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <dynamics damping="0.5" friction="0.1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0 0 0.3" rpy="1.5708 0 0"/>
    <parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
