<?xml version="1.0"?>
<!--
  Unitree A1 for caper, written from the numbers in the project's A1 fact sheet.
  Frames: x forward, y left, z up. With every joint at zero the legs hang straight down and
  each foot centre is 0.4 m below its hip joint.

  Trunk inertial: we use the 4.713 kg trunk (COM and inertia 0.01684 / 0.05658 / 0.06471) of the
  unitree_mujoco A1 model, not the 6.0 kg trunk of unitree_ros a1.urdf. The paper's Table I lists
  trunk inertia 0.017 / 0.056 / 0.065 and a 12 kg robot, and the authors' models take the trunk as
  4.713 kg. Legs, kinematics (hip x = 0.1805, hip link 0.0838, thigh = calf = 0.2) and foot radius
  are those of unitree_ros a1.urdf, which the authors also use. The imu link (1 g) is left out.
  Total mass: 4.713 + 4 x (0.696 + 1.013 + 0.166 + 0.06) = 4.713 + 4 x 1.935 = 12.453 kg.

  Joint limits are joint-side: 33.5 N m and 21 rad/s on every joint; damping 0.01 N m s/rad and
  Coulomb friction 0.2 N m as in a1.urdf.
  Collision: a box for the trunk, boxes along the thigh and calf, a 0.02 m sphere at each foot, and
  a small sphere at each knee (the calf origin): a knee touching the ground means the robot crashed.
-->
<robot name="a1">
  <link name="trunk">
    <inertial>
      <origin xyz="0.012731 0.002186 0.000515" rpy="0 0 0"/>
      <mass value="4.713"/>
      <inertia ixx="0.01683993" iyy="0.056579028" izz="0.064713601" ixy="8.3902e-05" ixz="0.000597679" iyz="2.5134e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.267 0.194 0.114"/></geometry>
    </collision>
  </link>

  <!-- FR leg -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.1805 -0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" iyy="0.00080749" izz="0.000552929" ixy="9.409e-06" ixz="-3.42e-07" iyz="4.66e-07"/>
    </inertial>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.0838 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" iyy="0.005139339" izz="0.001367788" ixy="-4.825e-06" ixz="0.000343869" iyz="-2.2448e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.034 0.0245 0.2"/></geometry>
    </collision>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" iyy="0.003014022" izz="3.2426e-05" ixy="0" ixz="-0.000141163" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.2"/></geometry>
    </collision>
    <!-- knee sphere: for detecting a crash, not for walking on -->
    <collision name="FR_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" iyy="9.6e-06" izz="9.6e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- FL leg -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.1805 0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" iyy="0.00080749" izz="0.000552929" ixy="-9.409e-06" ixz="-3.42e-07" iyz="-4.66e-07"/>
    </inertial>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.0838 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" iyy="0.005139339" izz="0.001367788" ixy="4.825e-06" ixz="0.000343869" iyz="2.2448e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.034 0.0245 0.2"/></geometry>
    </collision>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" iyy="0.003014022" izz="3.2426e-05" ixy="0" ixz="-0.000141163" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.2"/></geometry>
    </collision>
    <!-- knee sphere: for detecting a crash, not for walking on -->
    <collision name="FL_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" iyy="9.6e-06" izz="9.6e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- RR leg -->
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.1805 -0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" iyy="0.00080749" izz="0.000552929" ixy="-9.409e-06" ixz="3.42e-07" iyz="4.66e-07"/>
    </inertial>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.0838 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" iyy="0.005139339" izz="0.001367788" ixy="-4.825e-06" ixz="0.000343869" iyz="-2.2448e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.034 0.0245 0.2"/></geometry>
    </collision>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" iyy="0.003014022" izz="3.2426e-05" ixy="0" ixz="-0.000141163" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.2"/></geometry>
    </collision>
    <!-- knee sphere: for detecting a crash, not for walking on -->
    <collision name="RR_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" iyy="9.6e-06" izz="9.6e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- RL leg -->
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <origin xyz="-0.1805 0.047 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" iyy="0.00080749" izz="0.000552929" ixy="9.409e-06" ixz="3.42e-07" iyz="-4.66e-07"/>
    </inertial>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.0838 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" iyy="0.005139339" izz="0.001367788" ixy="4.825e-06" ixz="0.000343869" iyz="2.2448e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.034 0.0245 0.2"/></geometry>
    </collision>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="33.5" velocity="21"/>
    <dynamics damping="0.01" friction="0.2"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" iyy="0.003014022" izz="3.2426e-05" ixy="0" ixz="-0.000141163" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.2"/></geometry>
    </collision>
    <!-- knee sphere: for detecting a crash, not for walking on -->
    <collision name="RL_knee">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" iyy="9.6e-06" izz="9.6e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
