<!-- expect: link[l3].inertial: merged with the link it is fixed to, the body is not physical: expected principal moments satisfying the triangle inequality -->
<!-- A point mass (l2) and, on a fixed joint, a massless link with iyy = 0.35 alone (accepted:
     a lumped inertia on a massless link): merged, one body with mass that no mass distribution
     can have. -->
<robot name="arm">
  <link name="base"/>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="l2">
    <inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="l3">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0 0 0.3"/>
    <parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="l2"/><child link="l3"/>
  </joint>
</robot>
