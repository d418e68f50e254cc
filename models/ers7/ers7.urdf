<?xml version="1.0"?>
<!--
  Sony AIBO ERS-7: the robot description UCHILSIM (physics, rendering) and RobotModel (joint limits
  and speeds for the hardware abstraction layer) read. Written for UChile Legged; see docs/models.md.

  Sources (tags of shared/reference/robot-and-field-data.md):
    [SONY7]    Sony OPEN-R SDK "Model Information for ERS-7" (dimensions, software limits)
    [TK-KIN]   Tekkotsu ERS-7.kin (DH chains: joint positions and axes)
    [TK-INFO]  Tekkotsu ERS7Info.h (paw ball radius, MaxOutputSpeed in rad/s)
    [TK-MESH]  bounding boxes of the Tekkotsu Mirage meshes (sizes of the collision boxes only)
    [WB-PROTO] Webots AiboErs7.proto (masses: the ONLY source of masses, themselves guesses per
               WB-MODEL; maxTorque 5.4542 N m, which WB-MODEL calls a temporary placeholder)
    [WB-MODEL] Webots "Aibo ERS-7 Model Reference Guide"
    [D]        derived by us from tagged values (the arithmetic is in the comment)
    [U]        unverified: our estimate, no source states it

  Frames (docs/frames.md). Lengths in m, angles in rad, masses in kg. The root link `body` is the
  body frame B: origin at the body centre in the plane of the four J1 (rotator) axes, +x forward,
  +y left, +z up [TK-KIN base frame]. Every link frame is parallel to B at the all-zero pose (all
  joint origins have rpy 0), so each axis below reads directly in body axes. `camera` is the
  optical frame C: +z out of the lens, +x right in the image, +y down.

  Joints and signs (right-hand rule about the axis; axes and zero pose from [TK-KIN], agreeing with
  the axes of [WB-PROTO]; limits are Sony's software limits [SONY7 2.1.1], front/rear J1 split as
  in [SONY7 2.1.2]; velocity = max_speed [TK-INFO MaxOutputSpeed]; effort 5.4542 N m on every
  joint is the [WB-PROTO] placeholder: no real ERS-7 torque figure is known):

  joint                axis      positive angle                                    zero pose
  head_tilt            (0,-1,0)  neck tilts back: nose up (range -75..0: only down)  neck upright
  head_pan             (0,0,1)   head turns left (seen from above, counter-clockwise) face forward
  head_nod             (0,-1,0)  head pitches nose up about the top of the neck     face level
  front_*_rotator  J1  (0,-1,0)  leg swings forward (paw toward the head)          leg straight down
  rear_*_rotator   J1  (0,1,0)   leg swings backward (paw toward the tail)        leg straight down
  *_left_abductor  J2  (1,0,0)   leg swings out sideways, away from the body       leg in the J1 plane
  *_right_abductor J2  (-1,0,0)  leg swings out sideways, away from the body       leg in the J1 plane
  front_*_knee     J3  (0,-1,0)  lower leg swings forward (paw toward the head)    lower leg about along
  rear_*_knee      J3  (0,1,0)   lower leg swings backward (paw toward the tail)   the upper leg
  tail_tilt            (0,1,0)   tail tip moves forward, over the back [U: sense]  tail upright
  tail_pan             (1,0,0)   tail tip moves to the robot's right               tail upright
  mouth                (0,-1,0)  jaw closes (range -55..-3: negative opens)        jaw closed

  So positive J1 and J3 swing a leg away from the body's centre (front legs forward, rear legs
  backward), positive J2 swings any leg outward: Sony's mirrored ranges (front J1 -115..130, rear
  -130..115) say the same.

  Collisions: the report's parallelepiped-sphere model (section 6.2): boxes for the body, head
  and leg segments, a sphere at each paw (ball of foot radius 11.72 mm [TK-INFO]), a disc for each
  J1 rotor [WB-PROTO primitive]. Inertials: each link's mass spread uniformly over its collision
  primitives (section 6.2 "uniform distribution of mass"), computed by
  tools/urdf_inertials/urdf_inertials.py (run it in its write mode after changing a mass or
  a collision); uchilsim/model/test checks them within 1 %. Masses sum to 1.628 kg [WB-PROTO].
  Visuals: OBJ meshes made by tools/mesh_generator from these collisions; regenerate them after
  changing a collision.
-->
<robot name="ERS-7">

  <material name="robot_body"><color rgba="0.82 0.82 0.84 1"/></material>
  <material name="robot_gray"><color rgba="0.70 0.71 0.74 1"/></material>
  <material name="robot_dark"><color rgba="0.12 0.12 0.14 1"/></material>

  <!-- ============================================================== body -->
  <link name="body">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.613"/>  <!-- [WB-PROTO] Body -->
      <inertia ixx="0.00112894" ixy="0" ixz="0" iyy="0.00332042" iyz="0" izz="0.00321314"/>
    </inertial>
    <!-- Torso box: x -115..115, y -50..50, z -50..60 mm. [D] from the [TK-MESH] Body bounding box
         (x -117..116, y +-50, z -53..63), trimmed to the torso [U]. -->
    <collision name="torso">
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.23 0.10 0.11"/></geometry>
    </collision>
    <visual name="torso">
      <geometry><mesh filename="meshes/body.obj"/></geometry>
      <material name="robot_body"/>
    </visual>
  </link>

  <!-- ============================================================== head -->
  <!-- Neck tilt1 axis 2.5 mm ahead of the front J1 axis (65 + 2.5 = 67.5) and 19.5 mm above the
       J1 plane [SONY7 1.1; TK-KIN NECK:tilt r 67.5, d 19.5]. -->
  <joint name="head_tilt" type="revolute">
    <parent link="body"/>
    <child link="neck"/>
    <origin xyz="0.0675 0 0.0195" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -75 .. 0 deg [SONY7 2.1.1]; 3.185 rad/s [TK-INFO]; effort [WB-PROTO placeholder] -->
    <limit lower="-1.3089969389957472" upper="0" effort="5.4542" velocity="3.185"/>
  </joint>

  <link name="neck">
    <inertial>
      <origin xyz="0 0 0.0325" rpy="0 0 0"/>
      <mass value="0.015"/>  <!-- [WB-PROTO] Neck (tilt1 link) -->
      <inertia ixx="4.50125e-06" ixy="0" ixz="0" iyy="4.50125e-06" iyz="0" izz="1.44e-06"/>
    </inertial>
    <!-- The neck strut from the tilt1 axis up to the tilt2 axis (80 mm [SONY7 1.1]); 24 mm thick
         ([WB-PROTO] capsule r 11.7 mm [D]); z 5..60 mm to stay clear of the head box [U]. -->
    <collision name="strut">
      <origin xyz="0 0 0.0325" rpy="0 0 0"/>
      <geometry><box size="0.024 0.024 0.055"/></geometry>
    </collision>
    <visual name="strut">
      <geometry><mesh filename="meshes/neck.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- Pan about the neck's own axis. The axis passes through the tilt1 axis [TK-KIN NECK:pan
       d 0, r 0]; the joint sits at the top of the strut, at the tilt2 axis 80 mm up [SONY7 1.1;
       TK-KIN NECK:nod d 80; WB-PROTO pan anchor 0.08], which is the same axis line. -->
  <joint name="head_pan" type="revolute">
    <parent link="neck"/>
    <child link="head_base"/>
    <origin xyz="0 0 0.080" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -88 .. 88 deg [SONY7 2.1.1]; 10.057 rad/s [TK-INFO] -->
    <limit lower="-1.53588974175501" upper="1.53588974175501" effort="5.4542" velocity="10.057"/>
  </joint>

  <link name="head_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.010"/>  <!-- [WB-PROTO] Head base (pan link) -->
      <inertia ixx="9.63333e-07" ixy="0" ixz="0" iyy="5.46667e-07" iyz="0" izz="1.08333e-06"/>
    </inertial>
    <!-- The tilt2 hinge block at the top of the neck [U: size]. -->
    <collision name="hinge">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.020 0.030 0.016"/></geometry>
    </collision>
    <visual name="hinge">
      <geometry><mesh filename="meshes/head_base.obj"/></geometry>
      <material name="robot_dark"/>
    </visual>
  </link>

  <!-- Tilt2 ("nod") [TK-KIN NECK:nod: axis -y at the top of the neck]. -->
  <joint name="head_nod" type="revolute">
    <parent link="head_base"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -15 .. 45 deg [SONY7 2.1.1]; 5.781 rad/s [TK-INFO] -->
    <limit lower="-0.2617993877991494" upper="0.7853981633974483" effort="5.4542" velocity="5.781"/>
  </joint>

  <link name="head">
    <inertial>
      <origin xyz="0.0225 0 0.014" rpy="0 0 0"/>
      <!-- [D] 0.19 head [WB-PROTO] + 2 x 0.005 ears [WB-MODEL] (no ear joints here) - 0.01 given
           to the jaw [U] = 0.19 -->
      <mass value="0.19"/>
      <inertia ixx="0.000134077" ixy="0" ixz="0" iyy="0.000270259" iyz="0" izz="0.000282609"/>
    </inertial>
    <!-- Skull box in the head frame (origin on the tilt2 axis): x -35..80, y -34..34, z -17..45 mm.
         [D] from the [TK-MESH] Head bounding box (x -43..84, y -31..42, z +-46) and the
         [WB-PROTO] capsule radius 34 mm; the front face stops at 80 mm, just behind the camera
         (81.06 mm), so the camera sees out of the head [U]. -->
    <collision name="skull">
      <origin xyz="0.0225 0 0.014" rpy="0 0 0"/>
      <geometry><box size="0.115 0.068 0.062"/></geometry>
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

  <!-- Camera: 81.06 mm ahead of the tilt2 axis and 14.6 mm below it [SONY7 p.4; TK-KIN camera
       rows r 14.6, d 81.06; WB-PROTO camera translation]. rpy (-pi/2, 0, -pi/2) turns the head
       axes into the optical frame: x_C = -y_head (right), y_C = -z_head (down), z_C = +x_head
       (forward) [TK-KIN CameraFrame has the same axes]. -->
  <joint name="camera" type="fixed">
    <parent link="head"/>
    <child link="camera"/>
    <origin xyz="0.08106 0 -0.0146" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <!-- A frame only: no mass, no collision. -->
  <link name="camera"/>

  <!-- Mouth joint 40.0 mm ahead of the tilt2 axis and 17.5 mm below [SONY7 p.4; TK-KIN MOUTH
       r 43.6606 at -23.629 deg: 43.6606 cos 23.629 = 40.0, 43.6606 sin 23.629 = 17.5 [D]]. -->
  <joint name="mouth" type="revolute">
    <parent link="head"/>
    <child link="jaw"/>
    <origin xyz="0.040 0 -0.0175" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -55 .. -3 deg [SONY7 2.1.1]; 10.14 rad/s [TK-INFO] -->
    <limit lower="-0.9599310885968813" upper="-0.05235987755982989" effort="5.4542" velocity="10.14"/>
  </joint>

  <link name="jaw">
    <inertial>
      <origin xyz="0.02 0 -0.008" rpy="0 0 0"/>
      <mass value="0.010"/>  <!-- [U] taken out of the head's mass; no source gives the jaw's -->
      <inertia ixx="8.7e-07" ixy="0" ixz="0" iyy="1.45333e-06" iyz="0" izz="2.08333e-06"/>
    </inertial>
    <!-- Lower jaw from the mouth joint forward to the face (80 mm in the head frame) [U: size]. -->
    <collision name="jaw">
      <origin xyz="0.020 0 -0.008" rpy="0 0 0"/>
      <geometry><box size="0.040 0.030 0.012"/></geometry>
    </collision>
    <visual name="jaw">
      <geometry><mesh filename="meshes/jaw.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ============================================================== legs
       Shoulders (J1 and J2 axes intersect) at (+-65, +-62.5, 0) mm [SONY7 1.1: 130 between front
       and rear J1, 125 between left and right J2; TK-KIN rotor r 65, elvtr d 62.5; WB-PROTO anchors].
       Knee 69.5 mm below the shoulder along the leg and 9 mm ahead of it (front legs) or behind it
       (rear legs) [SONY7 "69.5" and "9"; TK-KIN knee r 69.5, d 9].
       Paw ball centre in the lower-leg frame (knee at 0): 4.7 mm outward [TK-KIN foot d 4.7] and
       front: 65.434 mm at 4.4088 deg behind the downward vertical [TK-KIN LFrFootFrame]:
              x = -65.434 sin 4.4088 = -5.030 mm, z = -65.434 cos 4.4088 = -65.240 mm [D];
       rear:  67.647 mm at 11.537 deg ahead of it [TK-KIN LBkFootFrame]:
              x = +67.647 sin 11.537 = 13.529 mm, z = -67.647 cos 11.537 = -66.280 mm [D].
       Ball radius 11.72 mm [TK-INFO BallOfFootRadius].
       So at the all-zero pose the paw balls' lowest points are 146.46 mm (front) and 147.50 mm (rear)
       below the J1 plane [D]; in Sony's drawn pose (knees at 30 deg) 140.2 and 145.4 mm, against
       Sony's 141 and 146 [SONY7 p.4: 69.5 + 71.5, 69.5 + 76.5].
       Masses: J1 link 0.05, upper leg 0.073, lower leg 0.073 [WB-PROTO].
       Boxes: upper leg 33 x 24 x 70 mm ([WB-PROTO] box 33 x 28 x 65; 24 wide to clear the torso
       box) [D]; lower leg 28 x 24 x 60 mm, from 10 mm above the knee to 50 mm below it, clear of
       the paw ball [U]; J1 rotor disc r 32 mm, 10 mm thick [WB-PROTO]. -->

  <!-- ............................................................ front left -->
  <joint name="front_left_rotator" type="revolute">
    <parent link="body"/>
    <child link="front_left_j1"/>
    <origin xyz="0.065 0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -115 .. 130 deg [SONY7 2.1.1, front]; 4.865 rad/s [TK-INFO] -->
    <limit lower="-2.007128639793479" upper="2.2689280275926285" effort="5.4542" velocity="4.865"/>
  </joint>
  <link name="front_left_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO] -->
      <inertia ixx="1.32167e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32167e-05"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.032" length="0.010"/></geometry>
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
    <!-- -10 .. 88 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.17453292519943295" upper="1.53588974175501" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="front_left_upper_leg">
    <inertial>
      <origin xyz="0.0045 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="3.33123e-05" ixy="0" ixz="0" iyy="3.64331e-05" iyz="0" izz="1.01288e-05"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.0045 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.033 0.024 0.070"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/front_left_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="front_left_knee" type="revolute">
    <parent link="front_left_upper_leg"/>
    <child link="front_left_lower_leg"/>
    <origin xyz="0.009 0 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -25 .. 122 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.4363323129985824" upper="2.129301687433082" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="front_left_lower_leg">
    <inertial>
      <origin xyz="-0.00286251 0.000673422 -0.0264821" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="4.08769e-05" ixy="1.06556e-07" ixz="-1.02567e-06" iyy="4.18203e-05" iyz="1.90535e-06" izz="7.91791e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0025 0 -0.020" rpy="0 0 0"/>
      <geometry><box size="0.028 0.024 0.060"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="-0.00503005 0.0047 -0.0652404" rpy="0 0 0"/>
      <geometry><sphere radius="0.01172"/></geometry>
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
    <origin xyz="0.065 -0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -115 .. 130 deg [SONY7 2.1.1, front]; 4.865 rad/s [TK-INFO] -->
    <limit lower="-2.007128639793479" upper="2.2689280275926285" effort="5.4542" velocity="4.865"/>
  </joint>
  <link name="front_right_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO] -->
      <inertia ixx="1.32167e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32167e-05"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.032" length="0.010"/></geometry>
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
    <!-- -10 .. 88 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.17453292519943295" upper="1.53588974175501" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="front_right_upper_leg">
    <inertial>
      <origin xyz="0.0045 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="3.33123e-05" ixy="0" ixz="0" iyy="3.64331e-05" iyz="0" izz="1.01288e-05"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="0.0045 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.033 0.024 0.070"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/front_right_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="front_right_knee" type="revolute">
    <parent link="front_right_upper_leg"/>
    <child link="front_right_lower_leg"/>
    <origin xyz="0.009 0 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -25 .. 122 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.4363323129985824" upper="2.129301687433082" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="front_right_lower_leg">
    <inertial>
      <origin xyz="-0.00286251 -0.000673422 -0.0264821" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="4.08769e-05" ixy="-1.06556e-07" ixz="-1.02567e-06" iyy="4.18203e-05" iyz="-1.90535e-06" izz="7.91791e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="-0.0025 0 -0.020" rpy="0 0 0"/>
      <geometry><box size="0.028 0.024 0.060"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="-0.00503005 -0.0047 -0.0652404" rpy="0 0 0"/>
      <geometry><sphere radius="0.01172"/></geometry>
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
    <origin xyz="-0.065 0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -130 .. 115 deg [SONY7 2.1.1, rear]; 4.865 rad/s [TK-INFO] -->
    <limit lower="-2.2689280275926285" upper="2.007128639793479" effort="5.4542" velocity="4.865"/>
  </joint>
  <link name="rear_left_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO] -->
      <inertia ixx="1.32167e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32167e-05"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.032" length="0.010"/></geometry>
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
    <!-- -10 .. 88 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.17453292519943295" upper="1.53588974175501" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="rear_left_upper_leg">
    <inertial>
      <origin xyz="-0.0045 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="3.33123e-05" ixy="0" ixz="0" iyy="3.64331e-05" iyz="0" izz="1.01288e-05"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="-0.0045 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.033 0.024 0.070"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/rear_left_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="rear_left_knee" type="revolute">
    <parent link="rear_left_upper_leg"/>
    <child link="rear_left_lower_leg"/>
    <origin xyz="-0.009 0 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -25 .. 122 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.4363323129985824" upper="2.129301687433082" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="rear_left_lower_leg">
    <inertial>
      <origin xyz="0.00750718 0.000673422 -0.0266311" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="4.17296e-05" ixy="-2.96051e-07" ixz="2.91517e-06" iyy="4.30585e-05" iyz="1.94914e-06" izz="8.30333e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="0.0065 0 -0.020" rpy="0 0 0"/>
      <geometry><box size="0.028 0.024 0.060"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="0.0135294 0.0047 -0.0662802" rpy="0 0 0"/>
      <geometry><sphere radius="0.01172"/></geometry>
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
    <origin xyz="-0.065 -0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -130 .. 115 deg [SONY7 2.1.1, rear]; 4.865 rad/s [TK-INFO] -->
    <limit lower="-2.2689280275926285" upper="2.007128639793479" effort="5.4542" velocity="4.865"/>
  </joint>
  <link name="rear_right_j1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>  <!-- [WB-PROTO] -->
      <inertia ixx="1.32167e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32167e-05"/>
    </inertial>
    <collision name="rotor">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.032" length="0.010"/></geometry>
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
    <!-- -10 .. 88 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.17453292519943295" upper="1.53588974175501" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="rear_right_upper_leg">
    <inertial>
      <origin xyz="-0.0045 0 -0.03" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="3.33123e-05" ixy="0" ixz="0" iyy="3.64331e-05" iyz="0" izz="1.01288e-05"/>
    </inertial>
    <collision name="thigh">
      <origin xyz="-0.0045 0 -0.030" rpy="0 0 0"/>
      <geometry><box size="0.033 0.024 0.070"/></geometry>
    </collision>
    <visual name="thigh">
      <geometry><mesh filename="meshes/rear_right_upper_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>
  <joint name="rear_right_knee" type="revolute">
    <parent link="rear_right_upper_leg"/>
    <child link="rear_right_lower_leg"/>
    <origin xyz="-0.009 0 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- -25 .. 122 deg [SONY7 2.1.1]; 5.280 rad/s [TK-INFO] -->
    <limit lower="-0.4363323129985824" upper="2.129301687433082" effort="5.4542" velocity="5.280"/>
  </joint>
  <link name="rear_right_lower_leg">
    <inertial>
      <origin xyz="0.00750718 -0.000673422 -0.0266311" rpy="0 0 0"/>
      <mass value="0.073"/>  <!-- [WB-PROTO] -->
      <inertia ixx="4.17296e-05" ixy="2.96051e-07" ixz="2.91517e-06" iyy="4.30585e-05" iyz="-1.94914e-06" izz="8.30333e-06"/>
    </inertial>
    <collision name="shank">
      <origin xyz="0.0065 0 -0.020" rpy="0 0 0"/>
      <geometry><box size="0.028 0.024 0.060"/></geometry>
    </collision>
    <collision name="paw">
      <origin xyz="0.0135294 -0.0047 -0.0662802" rpy="0 0 0"/>
      <geometry><sphere radius="0.01172"/></geometry>
    </collision>
    <visual name="shank">
      <geometry><mesh filename="meshes/rear_right_lower_leg.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

  <!-- ============================================================== tail
       Tail tilt axis at (-102, 0, 33) mm in the body frame [TK-KIN TAIL:tilt r -102, d 33; WB].
       Axes [TK-KIN; WB-PROTO tail tilt (0,1,0), pan (1,0,0)]. At the zero pose the tail points up
       [TK-KIN frames; TK-MESH zero-pose assembly]. -->
  <joint name="tail_tilt" type="revolute">
    <parent link="body"/>
    <child link="tail_base"/>
    <origin xyz="-0.102 0 0.033" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <!-- 5 .. 60 deg [SONY7 2.1.1]; 15.16 rad/s [TK-INFO] -->
    <limit lower="0.08726646259971647" upper="1.0471975511965976" effort="5.4542" velocity="15.16"/>
  </joint>
  <link name="tail_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>  <!-- [WB-PROTO] Tail base -->
      <inertia ixx="2.4e-08" ixy="0" ixz="0" iyy="2.4e-08" iyz="0" izz="2.4e-08"/>
    </inertial>
    <collision name="base">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.012"/></geometry>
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
    <axis xyz="1 0 0"/>
    <!-- -45 .. 45 deg [SONY7 2.1.1]; 15.16 rad/s [TK-INFO] -->
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="5.4542" velocity="15.16"/>
  </joint>
  <link name="tail">
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="0.005"/>  <!-- [WB-PROTO] Tail -->
      <inertia ixx="1.10167e-06" ixy="0" ixz="0" iyy="1.10167e-06" iyz="0" izz="1.2e-07"/>
    </inertial>
    <!-- The tail above the back, z 30..80 mm in the tail frame (above the torso box) [U: size;
         TK-MESH assembly shows about 90 mm of tail]. -->
    <collision name="tail">
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><box size="0.012 0.012 0.050"/></geometry>
    </collision>
    <visual name="tail">
      <geometry><mesh filename="meshes/tail.obj"/></geometry>
      <material name="robot_gray"/>
    </visual>
  </link>

</robot>
