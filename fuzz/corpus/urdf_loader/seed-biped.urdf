<?xml version="1.0"?>
<robot name="biped">
  <link name="pelvis"><inertial><origin xyz="0 0 0.15"/><mass value="20"/>
    <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.3"/></inertial></link>
  <link name="imu"/>
  <joint name="imu_mount" type="fixed"><parent link="pelvis"/><child link="imu"/>
    <origin xyz="-0.05 0 0.02"/></joint>
  <link name="l_thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="4"/>
    <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial></link>
  <link name="l_shin"><inertial><origin xyz="0 0 -0.2"/><mass value="3"/>
    <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.01"/></inertial></link>
  <link name="l_foot"><inertial><origin xyz="0.02 0 -0.05"/><mass value="1"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name="l_hip_pitch" type="revolute"><parent link="pelvis"/><child link="l_thigh"/>
    <origin xyz="0 0.1 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="200" velocity="10"/></joint>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shin"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.5" effort="200" velocity="10"/></joint>
  <joint name="l_ankle" type="fixed"><parent link="l_shin"/><child link="l_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0.1 0"/></joint>
  <link name="r_thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="4"/>
    <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial></link>
  <link name="r_shin"><inertial><origin xyz="0 0 -0.2"/><mass value="3"/>
    <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.01"/></inertial></link>
  <link name="r_foot"><inertial><origin xyz="0.02 0 -0.05"/><mass value="1"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name="r_hip_pitch" type="revolute"><parent link="pelvis"/><child link="r_thigh"/>
    <origin xyz="0 -0.1 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="200" velocity="10"/></joint>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shin"/>
    <origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.5" effort="200" velocity="10"/></joint>
  <joint name="r_ankle" type="fixed"><parent link="r_shin"/><child link="r_foot"/>
    <origin xyz="0 0 -0.4" rpy="0 0.1 0"/></joint>
</robot>
