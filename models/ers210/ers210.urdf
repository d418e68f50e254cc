<?xml version="1.0"?>
<!--
  Sony AIBO ERS-210: the robot description UCHILSIM (physics, rendering) and RobotModel (joint
  limits and speeds for the hardware abstraction layer) read. Written for UChile Legged; see
  docs/models.md. The ERS-210 data is thinner than the ERS-7's: read the [U] marks.

  Sources (tags of shared/reference/robot-and-field-data.md):
    [SONY210]  Sony "Model Information for ERS-210" (dimensions, software limits)
    [TK-KIN]   Tekkotsu ERS-210.kin: used for the head, mouth and tail only; its legs are ERS-7
               numbers (65, 69.5, 9), wrong for the ERS-210, so they are NOT used
    [TK-INFO]  Tekkotsu ERS210Info.h (paw ball diameter 27.922 mm, MaxOutputSpeed in rad/s)
    [WB-PROTO] Webots AiboErs7.proto: ERS-7 masses (WB-MODEL says they were inherited from the
               ERS-210 where possible) and the 5.4542 N m torque placeholder
    [D]        derived by us from tagged values (the arithmetic is in the comment)
    [U]        unverified: our estimate, no source states it

  Frames (docs/frames.md). Lengths in m, angles in rad, masses in kg. The root link `body` is the
  body frame B: origin at the body centre in the plane of the four J1 axes, +x forward, +y left,
  +z up. Every link frame is parallel to B at the all-zero pose (all joint origins have rpy 0).
  `camera` is the optical frame C: +z out of the lens, +x right in the image, +y down.

  Joints and signs (right-hand rule about the axis). The leg axes and signs are taken to be the
  ERS-7's ([TK-KIN] gives the ERS-210 the same leg rows; Sony's symmetric ranges say nothing)
  [U]; the head and tail axes are [TK-KIN]. Limits: Sony's software limits [SONY210];
  velocity = max_speed [TK-INFO MaxOutputSpeed]; effort 5.4542 N m is the [WB-PROTO] placeholder.

  joint                axis         positive angle                                   zero pose
  head_tilt            (0,-1,0)     neck tilts back: nose up                         neck upright
  head_pan             (0,0,1)      head turns left (counter-clockwise from above)   face forward
  head_nod (roll)      (1,0,0)      head rolls right: top of the head moves right    head level
  front_*_rotator  J1  (0,-1,0)     leg swings forward (paw toward the head)         leg straight down
  rear_*_rotator   J1  (0,1,0)      leg swings backward (paw toward the tail)        leg straight down
  *_left_abductor  J2  (1,0,0)      leg swings out sideways, away from the body      leg in the J1 plane
  *_right_abductor J2  (-1,0,0)     leg swings out sideways, away from the body      leg in the J1 plane
  front_*_knee     J3  (0,-1,0)     lower leg swings forward                         lower leg about along
  rear_*_knee      J3  (0,1,0)      lower leg swings backward                        the upper leg
  tail_tilt            (0,1,0)      tail tip (pointing back) moves up [U: sense]     tail back [U]
  tail_pan             (sin 15,0,cos 15)  tail tip moves to the robot's right        tail back [U]
  mouth                (0,-1,0)     jaw closes (range -47..-3: negative opens)        jaw closed

  Collisions: boxes for the body, head and leg segments, a sphere at each paw (radius 13.961 mm
  [TK-INFO: diameter 27.922]), a disc for each J1 rotor. Inertials: each link's mass spread
  uniformly over its collision primitives (report section 6.2), computed by
  tools/urdf_inertials/urdf_inertials.py; uchilsim/model/test checks them within 1 %. Masses: the
  ERS-7's [WB-PROTO] link by link [U], 1.628 kg in all. Visuals: OBJ meshes made by
  tools/mesh_generator from these collisions.
-->
<robot name="ERS-210">

  <material name="robot_body"><color rgba="0.82 0.82 0.84 1"/></material>
  <material name="robot_gray"><color rgba="0.70 0.71 0.74 1"/></material>
  <material name="robot_dark"><color rgba="0.12 0.12 0.14 1"/></material>

  <!-- ============================================================== body -->
  <link name="body">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.613"/>  <!-- [WB-PROTO] ERS-7 Body [U] -->
      <inertia ixx="0.00082755" ixy="0" ixz="0" iyy="0.00245711" iyz="0" izz="0.00245711"/>
    </inertial>
    <!-- Torso box x -100..100, y -45..45, z -35..55 mm [U]: about the ERS-7's scaled to the
         ERS-210's 119 mm between J1 axes [SONY210], narrow enough to clear the upper legs. -->
    <collision name="torso">
      <origin xyz="0 0 0.010" rpy="0 0 0"/>
      <geometry><box size="0.20 0.09 0.09"/></geometry>
    </collision>
    <visual name="torso">
      <geometry><mesh filename="meshes/body.obj"/></geometry>
      <material name="robot_body"/>
    </visual>
  </link>

  <!-- ============================================================== head -->
  <!-- Neck tilt axis 15.5 mm ahead of the front J1 axis (59.5 + 15.5 = 75) and 50 mm above the J1
       line [SONY210; TK-KIN NECK:tilt r 75, d 50]. -->
  <joint name="head_tilt" type="revolute">
    <parent link="body"/>
    <child link="neck"/>
    <origin xyz="0.075 0 0.050" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -82 .. 43 deg [SONY210]; 2.105 rad/s [TK-INFO] -->
    <limit lower="-1.4311699866353502" upper="0.7504915783575618" effort="5.4542" velocity="2.105"/>
  </joint>

  <link name="neck">
    <inertial>
      <origin xyz="0 0 0.017" rpy="0 0 0"/>
      <mass value="0.015"/>  <!-- [WB-PROTO] ERS-7 Neck [U] -->
      <inertia ixx="1.21e-06" ixy="0" ixz="0" iyy="1.21e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <!-- Neck strut, z 6..28 mm, clear of the head box [U]. -->
    <collision name="strut">
      <origin xyz="0 0 0.017" rpy="0 0 0"/>
      <geometry><box size="0.022 0.022 0.022"/></geometry>
    </collision>
    <visual name="strut">
      <geometry><mesh filename="meshes/neck.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- Pan and roll axes 48 mm above the tilt axis [SONY210; TK-KIN NECK:roll d 48]; the pan axis
       passes through the tilt axis [TK-KIN NECK:pan d 0, r 0]. -->
  <joint name="head_pan" type="revolute">
    <parent link="neck"/>
    <child link="head_base"/>
    <origin xyz="0 0 0.048" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -89.6 .. 89.6 deg [SONY210]; 3.0107 rad/s [TK-INFO] -->
    <limit lower="-1.5638150097869192" upper="1.5638150097869192" effort="5.4542" velocity="3.0107"/>
  </joint>

  <link name="head_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.010"/>  <!-- [WB-PROTO] ERS-7 Head base [U] -->
      <inertia ixx="4.53333e-07" ixy="0" ixz="0" iyy="4.53333e-07" iyz="0" izz="6.66667e-07"/>
    </inertial>
    <collision name="hinge">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.020 0.020 0.012"/></geometry>
    </collision>
    <visual name="hinge">
      <geometry><mesh filename="meshes/head_base.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>

  <!-- The ERS-210's third head joint is a roll about the forward axis [TK-KIN NECK:roll]. -->
  <joint name="head_nod" type="revolute">
    <parent link="head_base"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -29 .. 29 deg [SONY210]; 3.0107 rad/s [TK-INFO] -->
    <limit lower="-0.5061454830783556" upper="0.5061454830783556" effort="5.4542" velocity="3.0107"/>
  </joint>

  <link name="head">
    <inertial>
      <origin xyz="0.017 0 0.011" rpy="0 0 0"/>
      <!-- [D] as the ERS-7: 0.19 head + 0.01 ears - 0.01 jaw [WB-PROTO, WB-MODEL, U] -->
      <mass value="0.19"/>
      <inertia ixx="0.000128209" ixy="0" ixz="0" iyy="0.000193167" iyz="0" izz="0.000214849"/>
    </inertial>
    <!-- Head box in the head frame (origin on the roll axis): x -30..64, y -34.4..34.4, z -18..40 mm.
         Half width 34.4 mm [SONY210 head drawing]; the front stops at 64 mm, behind the camera
         (66.6 mm) [U: the rest]. -->
    <collision name="skull">
      <origin xyz="0.017 0 0.011" rpy="0 0 0"/>
      <geometry><box size="0.094 0.0688 0.058"/></geometry>
    </collision>
    <visual name="skull">
      <geometry><mesh filename="meshes/head.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
    <visual name="face">
      <geometry><mesh filename="meshes/head_face.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
    <visual name="ears">
      <geometry><mesh filename="meshes/head_ears.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>

  <!-- Camera 66.6 mm ahead of the roll axis, on it [SONY210; TK-KIN CameraFrame d 66.6, whose axes
       are the optical frame's]. rpy (-pi/2, 0, -pi/2): x_C = -y_head, y_C = -z_head, z_C = +x_head. -->
  <joint name="camera" type="fixed">
    <parent link="head"/>
    <child link="camera"/>
    <origin xyz="0.0666 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <!-- A frame only: no mass, no collision. -->
  <link name="camera"/>

  <!-- Mouth joint 19.955 mm ahead of the roll axis and 21.177 mm below it [TK-KIN MOUTH d 19.9547,
       r 21.1774]. -->
  <joint name="mouth" type="revolute">
    <parent link="head"/>
    <child link="jaw"/>
    <origin xyz="0.0199547 0 -0.0211774" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -47 .. -3 deg [SONY210]; 4.374 rad/s [TK-INFO] -->
    <limit lower="-0.8203047484373349" upper="-0.05235987755982989" effort="5.4542" velocity="4.374"/>
  </joint>

  <link name="jaw">
    <inertial>
      <origin xyz="0.022 0 -0.006" rpy="0 0 0"/>
      <mass value="0.010"/>  <!-- [U] as the ERS-7 -->
      <inertia ixx="7.73333e-07" ixy="0" ixz="0" iyy="1.73333e-06" iyz="0" izz="2.26667e-06"/>
    </inertial>
    <collision name="jaw">
      <origin xyz="0.022 0 -0.006" rpy="0 0 0"/>
      <geometry><box size="0.044 0.028 0.012"/></geometry>
    </collision>
    <visual name="jaw">
      <geometry><mesh filename="meshes/jaw.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ============================================================== legs
       Shoulders at (+-59.5, +-59.2, 0) mm: 119 mm between front and rear J1 axes [SONY210];
       59.2 = 118.4 / 2, the front-view shoulder width [D from SONY210; U: that it is the J2 axes'].
       Knee 64 mm below the shoulder and 12.8 mm ahead of it (front) or behind it (rear) [SONY210
       upper leg 64, knee offset 12.8; U: the sense of the offset, taken as on the ERS-7].
       Paw ball (radius 13.961 mm [TK-INFO]) centre in the lower-leg frame, knee at 0, from Sony's
       reference drawing read as knees at 35 deg [U] with the contact point 64.9 mm below and
       22.4 mm ahead of the knee (front), 74.9 below and 16.6 behind (rear) [SONY210]; the centre is
       a radius above the contact, turned back by 35 deg about the knee axis [D]:
         front (22.4, -64.9 + 13.961) turned by -35 deg: x = -10.868, z = -54.575 mm
         rear  (-16.6, -74.9 + 13.961) turned by +35 deg: x = 21.355, z = -59.440 mm
       and 0.5 mm outward of the shoulder plane (paws 119.4 mm apart [SONY210]) [D].
       So the body stands 132.5 mm (front) and 137.4 mm (rear) above the paws at the all-zero pose
       [D]. Masses as the ERS-7 [WB-PROTO, U]. Box and disc sizes [U]. -->

  <!-- ............................................................ front left -->
  <joint name="front_left_rotator" type="revolute">
    <parent link="body"/>
    <child link="front_left_j1"/>
    <origin xyz="0.0595 0.0592 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -117 .. 117 deg [SONY210]; 2.8143 rad/s [TK-INFO] -->
    <limit lower="-2.0420352248333655" upper="2.0420352248333655" effort="5.4542" velocity="2.8143"/>
  </joint>
  <link name="front_left_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="8.22917e-06" ixy="0" ixz="0" iyy="1.5625e-05" iyz="0" izz="8.22917e-06"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.010"/></geometry>
    </collision>
    <visual name="rotor">
      <geometry><mesh filename="meshes/front_left_j1.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>
  <joint name="front_left_abductor" type="revolute">
    <parent link="front_left_j1"/>
    <child link="front_left_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -11 .. 89 deg [SONY210]; 2.4980 rad/s [TK-INFO] -->
    <limit lower="-0.19198621771937624" upper="1.5533430342749532" effort="5.4542" velocity="2.4980"/>
  </joint>
  <link name="front_left_upper_leg">
    <inertial>
      <origin xyz="0.0064 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.10737e-05" ixy="0" ixz="0" iyy="3.36043e-05" iyz="0" izz="8.41933e-06"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.0064 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.030 0.022 0.068"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/front_left_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="front_left_knee" type="revolute">
    <parent link="front_left_upper_leg"/>
    <child link="front_left_lower_leg"/>
    <origin xyz="0.0128 0 -0.064" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -27 .. 147 deg [SONY210]; 2.8362 rad/s [TK-INFO] -->
    <limit lower="-0.47123889803846897" upper="2.5656340004316642" effort="5.4542" velocity="2.8362"/>
  </joint>
  <link name="front_left_lower_leg">
    <inertial>
      <origin xyz="-0.0064249 0.000151129 -0.0269619" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.68722e-05" ixy="4.90226e-08" ixz="-3.88013e-06" iyy="3.83077e-05" iyz="3.04639e-07" izz="7.27223e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0045 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.046"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="-0.0108684 0.0005 -0.0545749" rpy="0 0 0"/>
      <geometry><sphere radius="0.013961"/></geometry>
    </collision>
    <visual name="shank">
      <geometry><mesh filename="meshes/front_left_lower_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ............................................................ front right -->
  <joint name="front_right_rotator" type="revolute">
    <parent link="body"/>
    <child link="front_right_j1"/>
    <origin xyz="0.0595 -0.0592 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -117 .. 117 deg [SONY210]; 2.8143 rad/s [TK-INFO] -->
    <limit lower="-2.0420352248333655" upper="2.0420352248333655" effort="5.4542" velocity="2.8143"/>
  </joint>
  <link name="front_right_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="8.22917e-06" ixy="0" ixz="0" iyy="1.5625e-05" iyz="0" izz="8.22917e-06"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.010"/></geometry>
    </collision>
    <visual name="rotor">
      <geometry><mesh filename="meshes/front_right_j1.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>
  <joint name="front_right_abductor" type="revolute">
    <parent link="front_right_j1"/>
    <child link="front_right_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- -11 .. 89 deg [SONY210]; 2.4980 rad/s [TK-INFO] -->
    <limit lower="-0.19198621771937624" upper="1.5533430342749532" effort="5.4542" velocity="2.4980"/>
  </joint>
  <link name="front_right_upper_leg">
    <inertial>
      <origin xyz="0.0064 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.10737e-05" ixy="0" ixz="0" iyy="3.36043e-05" iyz="0" izz="8.41933e-06"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.0064 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.030 0.022 0.068"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/front_right_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="front_right_knee" type="revolute">
    <parent link="front_right_upper_leg"/>
    <child link="front_right_lower_leg"/>
    <origin xyz="0.0128 0 -0.064" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -27 .. 147 deg [SONY210]; 2.8362 rad/s [TK-INFO] -->
    <limit lower="-0.47123889803846897" upper="2.5656340004316642" effort="5.4542" velocity="2.8362"/>
  </joint>
  <link name="front_right_lower_leg">
    <inertial>
      <origin xyz="-0.0064249 -0.000151129 -0.0269619" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.68722e-05" ixy="-4.90226e-08" ixz="-3.88013e-06" iyy="3.83077e-05" iyz="-3.04639e-07" izz="7.27223e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0045 0 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.046"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="-0.0108684 -0.0005 -0.0545749" rpy="0 0 0"/>
      <geometry><sphere radius="0.013961"/></geometry>
    </collision>
    <visual name="shank">
      <geometry><mesh filename="meshes/front_right_lower_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ............................................................ rear left -->
  <joint name="rear_left_rotator" type="revolute">
    <parent link="body"/>
    <child link="rear_left_j1"/>
    <origin xyz="-0.0595 0.0592 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -117 .. 117 deg [SONY210]; 2.8143 rad/s [TK-INFO] -->
    <limit lower="-2.0420352248333655" upper="2.0420352248333655" effort="5.4542" velocity="2.8143"/>
  </joint>
  <link name="rear_left_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="8.22917e-06" ixy="0" ixz="0" iyy="1.5625e-05" iyz="0" izz="8.22917e-06"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.010"/></geometry>
    </collision>
    <visual name="rotor">
      <geometry><mesh filename="meshes/rear_left_j1.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>
  <joint name="rear_left_abductor" type="revolute">
    <parent link="rear_left_j1"/>
    <child link="rear_left_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -11 .. 89 deg [SONY210]; 2.4980 rad/s [TK-INFO] -->
    <limit lower="-0.19198621771937624" upper="1.5533430342749532" effort="5.4542" velocity="2.4980"/>
  </joint>
  <link name="rear_left_upper_leg">
    <inertial>
      <origin xyz="-0.0064 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.10737e-05" ixy="0" ixz="0" iyy="3.36043e-05" iyz="0" izz="8.41933e-06"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="-0.0064 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.030 0.022 0.068"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/rear_left_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="rear_left_knee" type="revolute">
    <parent link="rear_left_upper_leg"/>
    <child link="rear_left_lower_leg"/>
    <origin xyz="-0.0128 0 -0.064" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -27 .. 147 deg [SONY210]; 2.8362 rad/s [TK-INFO] -->
    <limit lower="-0.47123889803846897" upper="2.5656340004316642" effort="5.4542" velocity="2.8362"/>
  </joint>
  <link name="rear_left_lower_leg">
    <inertial>
      <origin xyz="0.0125209 0.000142484 -0.029094" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="4.13964e-05" ixy="-9.189e-08" ixz="7.79957e-06" iyy="4.44984e-05" iyz="3.15637e-07" izz="8.94197e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="0.009 0 -0.017" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.050"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="0.0213553 0.0005 -0.0594397" rpy="0 0 0"/>
      <geometry><sphere radius="0.013961"/></geometry>
    </collision>
    <visual name="shank">
      <geometry><mesh filename="meshes/rear_left_lower_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ............................................................ rear right -->
  <joint name="rear_right_rotator" type="revolute">
    <parent link="body"/>
    <child link="rear_right_j1"/>
    <origin xyz="-0.0595 -0.0592 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -117 .. 117 deg [SONY210]; 2.8143 rad/s [TK-INFO] -->
    <limit lower="-2.0420352248333655" upper="2.0420352248333655" effort="5.4542" velocity="2.8143"/>
  </joint>
  <link name="rear_right_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="8.22917e-06" ixy="0" ixz="0" iyy="1.5625e-05" iyz="0" izz="8.22917e-06"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.010"/></geometry>
    </collision>
    <visual name="rotor">
      <geometry><mesh filename="meshes/rear_right_j1.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>
  <joint name="rear_right_abductor" type="revolute">
    <parent link="rear_right_j1"/>
    <child link="rear_right_upper_leg"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <!-- -11 .. 89 deg [SONY210]; 2.4980 rad/s [TK-INFO] -->
    <limit lower="-0.19198621771937624" upper="1.5533430342749532" effort="5.4542" velocity="2.4980"/>
  </joint>
  <link name="rear_right_upper_leg">
    <inertial>
      <origin xyz="-0.0064 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="3.10737e-05" ixy="0" ixz="0" iyy="3.36043e-05" iyz="0" izz="8.41933e-06"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="-0.0064 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.030 0.022 0.068"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/rear_right_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="rear_right_knee" type="revolute">
    <parent link="rear_right_upper_leg"/>
    <child link="rear_right_lower_leg"/>
    <origin xyz="-0.0128 0 -0.064" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -27 .. 147 deg [SONY210]; 2.8362 rad/s [TK-INFO] -->
    <limit lower="-0.47123889803846897" upper="2.5656340004316642" effort="5.4542" velocity="2.8362"/>
  </joint>
  <link name="rear_right_lower_leg">
    <inertial>
      <origin xyz="0.0125209 -0.000142484 -0.029094" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="4.13964e-05" ixy="9.189e-08" ixz="7.79957e-06" iyy="4.44984e-05" iyz="-3.15637e-07" izz="8.94197e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="0.009 0 -0.017" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.050"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="0.0213553 -0.0005 -0.0594397" rpy="0 0 0"/>
      <geometry><sphere radius="0.013961"/></geometry>
    </collision>
    <visual name="shank">
      <geometry><mesh filename="meshes/rear_right_lower_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ============================================================== tail
       Tail tilt axis at (-76.937, 0, 53) mm [TK-KIN TAIL:tilt r -76.937, d 53; U: TK-KIN's body
       frame for the ERS-210 has ERS-7 legs]. Pan axis turned 15 deg forward from the vertical
       [TK-KIN TAIL:pan theta 15 deg]: (sin 15, 0, cos 15) [D]. Tail pointing back [U]. -->
  <joint name="tail_tilt" type="revolute">
    <parent link="body"/>
    <child link="tail_base"/>
    <origin xyz="-0.076937 0 0.053" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -22 .. 22 deg [SONY210]; 4.4724 rad/s [TK-INFO] -->
    <limit lower="-0.3839724354387525" upper="0.3839724354387525" effort="5.4542" velocity="4.4724"/>
  </joint>
  <link name="tail_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="1.66667e-08" ixy="0" ixz="0" iyy="1.66667e-08" iyz="0" izz="1.66667e-08"/>
    </inertial>
    <collision name="base">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.010 0.010 0.010"/></geometry>
    </collision>
    <visual name="base">
      <geometry><mesh filename="meshes/tail_base.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>
  <joint name="tail_pan" type="revolute">
    <parent link="tail_base"/>
    <child link="tail"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0.25881904510252074 0 0.9659258262890683"/>
    <!-- -22 .. 22 deg [SONY210]; 4.4724 rad/s [TK-INFO] -->
    <limit lower="-0.3839724354387525" upper="0.3839724354387525" effort="5.4542" velocity="4.4724"/>
  </joint>
  <link name="tail">
    <inertial>
      <origin xyz="-0.027 0 0.0095" rpy="0 0 0"/>
      <mass value="0.005"/>  <!-- [WB-PROTO, U] -->
      <inertia ixx="1.2e-07" ixy="0" ixz="0" iyy="1.10167e-06" iyz="0" izz="1.10167e-06"/>
    </inertial>
    <!-- x -52..-2, z 3.5..15.5 mm in the tail frame: above the torso box [U]. -->
    <collision name="tail">
      <origin xyz="-0.027 0 0.0095" rpy="0 0 0"/>
      <geometry><box size="0.050 0.012 0.012"/></geometry>
    </collision>
    <visual name="tail">
      <geometry><mesh filename="meshes/tail.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

</robot>
