<!-- Found by urdf_reader_fuzzer: links a and b form a loop apart from the chain base -> l1.
     dyngen accepted the file (its only root is base) and urdf::parseURDF leaked the loop's links
     (1104 bytes under LeakSanitizer: a shared_ptr cycle); now a located error before urdfdom. -->
<robot name="arm">
  <link name="base"/>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="a"/>
  <link name="b"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>
