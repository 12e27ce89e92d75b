<?xml version="1.0" encoding="utf-8"?>
<!-- Franka Emika Panda arm with its hand, collision geometry only: expanded by hand from
     franka_ros (github.com/frankaemika/franka_ros, commit c11f000c, Apache-2.0, see LICENSE and
     NOTICE) franka_description/robots/common/franka_arm.xacro, franka_hand.xacro and
     panda/joint_limits.yaml, without the fingers and the coarse "_sc" self-collision capsules. -->
<robot name="panda">
  <link name="panda_link0">
    <collision>
      <geometry>
        <mesh filename="meshes/link0.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <collision>
      <geometry>
        <mesh filename="meshes/link1.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link2">
    <collision>
      <geometry>
        <mesh filename="meshes/link2.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link3">
    <collision>
      <geometry>
        <mesh filename="meshes/link3.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link4">
    <collision>
      <geometry>
        <mesh filename="meshes/link4.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link5">
    <collision>
      <geometry>
        <mesh filename="meshes/link5.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link6">
    <collision>
      <geometry>
        <mesh filename="meshes/link6.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_link7">
    <collision>
      <geometry>
        <mesh filename="meshes/link7.stl"/>
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.333"/>
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87.0"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <origin rpy="-1.570796326795 0 0" xyz="0 0 0"/>
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87.0"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <origin rpy="1.570796326795 0 0" xyz="0 -0.316 0"/>
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87.0"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <origin rpy="1.570796326795 0 0" xyz="0.0825 0 0"/>
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87.0"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <origin rpy="-1.570796326795 0 0" xyz="-0.0825 0.384 0"/>
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12.0"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <origin rpy="1.570796326795 0 0" xyz="0 0 0"/>
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12.0"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <origin rpy="1.570796326795 0 0" xyz="0.088 0 0"/>
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12.0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107"/>
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
  </joint>
  <link name="panda_hand">
    <collision>
      <geometry>
        <mesh filename="meshes/hand.stl"/>
      </geometry>
    </collision>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <origin rpy="0 0 -0.785398163397" xyz="0 0 0"/>
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
  </joint>
</robot>
