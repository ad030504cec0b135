<!-- expect: link[a]: link "a" is on a loop of joints that no root link reaches -->
<robot name="arm">
  <link name="base"/>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="ja" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="jb" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>
