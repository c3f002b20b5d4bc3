<?xml version="1.0"?>
<robot name="test_biped">
  <link name="WAIST">
    <inertial>
      <origin xyz="0.01 -0.005 0.03" rpy="0.1 0.0 0.2"/>
      <mass value="12.0"/>
      <inertia ixx="0.1" ixy="0.002" ixz="-0.001" iyy="0.08" iyz="0.003" izz="0.05"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <link name="IMU"/>
  <joint name="IMU_FIXED" type="fixed">
    <parent link="WAIST"/><child link="IMU"/>
    <origin xyz="-0.05 0.01 0.08" rpy="0.0 0.0 3.14159"/>
  </joint>
  <link name="R_HIP_Y_LINK">
    <inertial>
      <origin xyz="0.0 -0.002 -0.05" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.0" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_HIP_Y" type="revolute">
    <parent link="WAIST"/><child link="R_HIP_Y_LINK"/>
    <origin xyz="0.0 -0.06 -0.05" rpy="0.0 0.02 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="R_HIP_R_LINK">
    <inertial>
      <origin xyz="0.01 -0.002 -0.05" rpy="0.0 0.1 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.001" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_HIP_R" type="revolute">
    <parent link="R_HIP_Y_LINK"/><child link="R_HIP_R_LINK"/>
    <origin xyz="0.01 0.0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="R_HIP_P_LINK">
    <inertial>
      <origin xyz="0.02 -0.002 -0.05" rpy="0.0 0.2 0.0"/>
      <mass value="1.6"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.002" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_HIP_P" type="revolute">
    <parent link="R_HIP_R_LINK"/><child link="R_HIP_P_LINK"/>
    <origin xyz="0.0 -0.005 0.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="R_KNEE_LINK">
    <inertial>
      <origin xyz="0.03 -0.002 -0.05" rpy="0.0 0.30000000000000004 0.0"/>
      <mass value="1.9"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.003" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_KNEE" type="revolute">
    <parent link="R_HIP_P_LINK"/><child link="R_KNEE_LINK"/>
    <origin xyz="0.02 0.0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.6" effort="100" velocity="5"/>
  </joint>
  <link name="R_ANKLE_P_LINK">
    <inertial>
      <origin xyz="0.04 -0.002 -0.05" rpy="0.0 0.4 0.0"/>
      <mass value="2.2"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.004" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_ANKLE_P" type="revolute">
    <parent link="R_KNEE_LINK"/><child link="R_ANKLE_P_LINK"/>
    <origin xyz="-0.01 0.0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.7" effort="100" velocity="5"/>
  </joint>
  <link name="R_ANKLE_R_LINK">
    <inertial>
      <origin xyz="0.05 -0.002 -0.05" rpy="0.0 0.5 0.0"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.005" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_ANKLE_R" type="revolute">
    <parent link="R_ANKLE_P_LINK"/><child link="R_ANKLE_R_LINK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="R_ANKLE_FT"/>
  <joint name="R_ANKLE_FT_FIXED" type="fixed">
    <parent link="R_ANKLE_R_LINK"/><child link="R_ANKLE_FT"/>
    <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="R_SOLE"/>
  <joint name="R_SOLE_FIXED" type="fixed">
    <parent link="R_ANKLE_R_LINK"/><child link="R_SOLE"/>
    <origin xyz="0.015 0.0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="L_HIP_Y_LINK">
    <inertial>
      <origin xyz="0.0 0.002 -0.05" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.0" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_HIP_Y" type="revolute">
    <parent link="WAIST"/><child link="L_HIP_Y_LINK"/>
    <origin xyz="0.0 0.06 -0.05" rpy="0.0 0.02 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.5" effort="100" velocity="5"/>
  </joint>
  <link name="L_HIP_R_LINK">
    <inertial>
      <origin xyz="0.01 0.002 -0.05" rpy="0.0 0.1 0.0"/>
      <mass value="1.3"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.001" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_HIP_R" type="revolute">
    <parent link="L_HIP_Y_LINK"/><child link="L_HIP_R_LINK"/>
    <origin xyz="0.01 0.0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="L_HIP_P_LINK">
    <inertial>
      <origin xyz="0.02 0.002 -0.05" rpy="0.0 0.2 0.0"/>
      <mass value="1.6"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.002" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_HIP_P" type="revolute">
    <parent link="L_HIP_R_LINK"/><child link="L_HIP_P_LINK"/>
    <origin xyz="0.0 0.005 0.0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="L_KNEE_LINK">
    <inertial>
      <origin xyz="0.03 0.002 -0.05" rpy="0.0 0.30000000000000004 0.0"/>
      <mass value="1.9"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.003" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_KNEE" type="revolute">
    <parent link="L_HIP_P_LINK"/><child link="L_KNEE_LINK"/>
    <origin xyz="0.02 0.0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.6" effort="100" velocity="5"/>
  </joint>
  <link name="L_ANKLE_P_LINK">
    <inertial>
      <origin xyz="0.04 0.002 -0.05" rpy="0.0 0.4 0.0"/>
      <mass value="2.2"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.004" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_ANKLE_P" type="revolute">
    <parent link="L_KNEE_LINK"/><child link="L_ANKLE_P_LINK"/>
    <origin xyz="-0.01 0.0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.7" effort="100" velocity="5"/>
  </joint>
  <link name="L_ANKLE_R_LINK">
    <inertial>
      <origin xyz="0.05 0.002 -0.05" rpy="0.0 0.5 0.0"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="0.0" ixz="0.005" iyy="0.02" iyz="0.0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_ANKLE_R" type="revolute">
    <parent link="L_ANKLE_P_LINK"/><child link="L_ANKLE_R_LINK"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="L_ANKLE_FT"/>
  <joint name="L_ANKLE_FT_FIXED" type="fixed">
    <parent link="L_ANKLE_R_LINK"/><child link="L_ANKLE_FT"/>
    <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="L_SOLE"/>
  <joint name="L_SOLE_FIXED" type="fixed">
    <parent link="L_ANKLE_R_LINK"/><child link="L_SOLE"/>
    <origin xyz="0.015 0.0 -0.105" rpy="0 0 0"/>
  </joint>
  <link name="CHEST_Y_LINK">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="CHEST_Y" type="revolute">
    <parent link="WAIST"/><child link="CHEST_Y_LINK"/>
    <origin xyz="0.0 0.0 0.12" rpy="0 0 0"/>
    <axis xyz="0.1 0.0 0.995"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="CHEST_P_LINK">
    <inertial>
      <origin xyz="0.02 0.0 0.15" rpy="0 0.05 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.2" ixy="0.001" ixz="0.002" iyy="0.15" iyz="0.0" izz="0.1"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="CHEST_P" type="revolute">
    <parent link="CHEST_Y_LINK"/><child link="CHEST_P_LINK"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="HEAD_Y_LINK">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="HEAD_Y" type="revolute">
    <parent link="CHEST_P_LINK"/><child link="HEAD_Y_LINK"/>
    <origin xyz="0.0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="5"/>
  </joint>
  <link name="HEAD_P_LINK">
    <inertial>
      <origin xyz="0.03 0 0.08" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="HEAD_P" type="revolute">
    <parent link="HEAD_Y_LINK"/><child link="HEAD_P_LINK"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.8" effort="100" velocity="5"/>
  </joint>
  <link name="R_SHOULDER_P_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_SHOULDER_P" type="revolute">
    <parent link="CHEST_P_LINK"/><child link="R_SHOULDER_P_LINK"/>
    <origin xyz="0.0 -0.25 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_SHOULDER_R_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_SHOULDER_R" type="revolute">
    <parent link="R_SHOULDER_P_LINK"/><child link="R_SHOULDER_R_LINK"/>
    <origin xyz="0 -0.01 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_SHOULDER_Y_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_SHOULDER_Y" type="revolute">
    <parent link="R_SHOULDER_R_LINK"/><child link="R_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 -0.1" rpy="0.06 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_ELBOW_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_ELBOW" type="revolute">
    <parent link="R_SHOULDER_Y_LINK"/><child link="R_ELBOW_LINK"/>
    <origin xyz="0.0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_WRIST_Y_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.2000000000000002"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_WRIST_Y" type="revolute">
    <parent link="R_ELBOW_LINK"/><child link="R_WRIST_Y_LINK"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_WRIST_P_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_WRIST_P" type="revolute">
    <parent link="R_WRIST_Y_LINK"/><child link="R_WRIST_P_LINK"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_HAND_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.4000000000000001"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_HAND" type="revolute">
    <parent link="R_WRIST_P_LINK"/><child link="R_HAND_LINK"/>
    <origin xyz="0 -0.01 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="R_TOOL">
    <inertial>
      <origin xyz="0.0 0.0 -0.03" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="R_TOOL_FIXED" type="fixed">
    <parent link="R_HAND_LINK"/><child link="R_TOOL"/>
    <origin xyz="0.0 0.0 -0.06" rpy="0.0 0.3 0.0"/>
  </joint>
  <link name="L_SHOULDER_P_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_SHOULDER_P" type="revolute">
    <parent link="CHEST_P_LINK"/><child link="L_SHOULDER_P_LINK"/>
    <origin xyz="0.0 0.25 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_SHOULDER_R_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_SHOULDER_R" type="revolute">
    <parent link="L_SHOULDER_P_LINK"/><child link="L_SHOULDER_R_LINK"/>
    <origin xyz="0 0.01 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_SHOULDER_Y_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_SHOULDER_Y" type="revolute">
    <parent link="L_SHOULDER_R_LINK"/><child link="L_SHOULDER_Y_LINK"/>
    <origin xyz="0 0 -0.1" rpy="0.06 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_ELBOW_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_ELBOW" type="revolute">
    <parent link="L_SHOULDER_Y_LINK"/><child link="L_ELBOW_LINK"/>
    <origin xyz="0.0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_WRIST_Y_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.2000000000000002"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_WRIST_Y" type="revolute">
    <parent link="L_ELBOW_LINK"/><child link="L_WRIST_Y_LINK"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_WRIST_P_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_WRIST_P" type="revolute">
    <parent link="L_WRIST_Y_LINK"/><child link="L_WRIST_P_LINK"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_HAND_LINK">
    <inertial>
      <origin xyz="0.0 0.0 -0.04" rpy="0 0 0"/>
      <mass value="1.4000000000000001"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_HAND" type="revolute">
    <parent link="L_WRIST_P_LINK"/><child link="L_HAND_LINK"/>
    <origin xyz="0 0.01 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="5"/>
  </joint>
  <link name="L_TOOL">
    <inertial>
      <origin xyz="0.0 0.0 -0.03" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0.0005" iyy="0.01" iyz="-0.0007" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="L_TOOL_FIXED" type="fixed">
    <parent link="L_HAND_LINK"/><child link="L_TOOL"/>
    <origin xyz="0.0 0.0 -0.06" rpy="0.0 0.3 0.0"/>
  </joint>
</robot>
