<!-- expect: link[l1]: missing <inertial>: gravity needs the mass properties of every moving link -->
<!-- args: --functions forward_kinematics,gravity -->
<robot name="arm">
  <!-- A kinematics-only file (no <inertial> anywhere), as ros-industrial support packages are:
       the kinematic functions can be generated, gravity cannot. -->
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0 0 0.3"/>
    <parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
