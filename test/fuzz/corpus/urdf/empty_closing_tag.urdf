<robot name="r">
  <link name="base"><inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz]="1"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></></inertial>
    <colli></inertial>
    <colli></inertial>
    <colli></inertial>
    <collicollision></link>
  <link name="b"><inertial><origin xyz="0 0 -0.1" rpy="0 0.3 0"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0""iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="foot"><collision><geometry><sphere radius="0.02"/></geometry></collision></link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="b"/><axi 0"/>
    <limit lower="-1" upper="1.5" effort="33" velocity="21"/><dynamics damping="0.3" friction="0.4"/><¯joint>
 nan <joint name="foot_fixed" type="fixed"><parent link="b"/><child link="foot"/><origin xyz="0 0 -0.2"/></joint>
</robot>
