<?xml version="1.0"?>
<!--
  PUMA 560 finger arm of the tactus bench, in the seed's zero configuration
  (Petroff 2006, sections 5.1 and 5.11, Appendix C.5). SI units.

  Link lengths (seed 5.1, inches converted exactly at 0.0254 m/in):
    l0 = 26.45 in = 0.67183 m   shoulder height
    l1 =  9.2  in = 0.23368 m   } shoulder offset along y is l3 - l1 = -5.5 in = -0.1397 m
    l3 =  3.7  in = 0.09398 m   }
    l2 = 17.0  in = 0.4318 m    upper arm
    l4 = 17.05 in = 0.43307 m   forearm
    l5 =  6.0  in = 0.1524 m    finger, wrist centre to fingertip

  At zero the upper arm points along +x, the forearm hangs down (-z) and the
  finger points along +x. Joint axes and points, as in C.5:
    w = z, y, -y, z, y, -x
    q = (0,0,0), (0,0,l0), (l2,0,l0), (l2,l3-l1,0), (l2,0,l0-l4), (0,l3-l1,l0-l4)
  and the fingertip frame f is at (l2+l5, l3-l1, l0-l4) with R = I (C.5 igsto).
  Joint frames here sit on those axes (joints 4-6 at the wrist centre).

  Joint limits: the seed gives none. These are the PUMA 560 ranges tabulated
  in Corke's Robotics Toolbox (mdl_puma560, from the Unimate manual; degrees):
    j1 -160..160, j2 -45..225, j3 -225..45, j4 -110..170, j5 -100..100, j6 -266..266,
  in that model's DH zero pose (upper arm horizontal, forearm up, wrist straight),
  mapped to this zero pose:
    j1: same axis and zero                         -> [-160, 160]
    j2: axis reversed (+theta lowers the arm here)  -> [-225, 45]
    j3: zero is forearm down, +180 deg from DH zero -> [-45, 225]
    j4: axis reversed                               -> [-170, 110]  (zero offset approximate)
    j5: zero is the wrist bent 90 deg               -> [-10, 190]   (straight wrist, singular, at +90)
    j6: symmetric                                   -> [-266, 266]
  Velocity and effort: not used by the kinematics; nominal values that the
  simulation issue replaces with cited motor data.

  Visuals (docs/render.md): links 0-5 use the PUMA 560 meshes of the
  rtb-data package (MIT; models/meshes/puma560/LICENSE), drawn in the
  standard-DH frames of the Robotics Toolbox's Puma560 model. Their origins
  below come from scripts/puma_mesh_offsets.py, which poses that DH arm like
  this zero configuration and moves the meshes onto these axes. Approximate:
  the DH model has a3 = 20.3 mm (here 0), so the forearm mesh is tilted 2.7 deg
  about the elbow axis to put its wrist under the elbow; its shoulder offset
  d3 = 150.05 mm (here l1 - l3 = 139.7 mm), so the upper arm, forearm and wrist
  meshes sit 10.35 mm closer to the base along y; d1 and d4 differ by
  0.17 mm and 1.3 mm. The flange, the 1/2 in finger rod and (in the renderer,
  from config/testbed.yaml) the tip ball are primitives. Visual only: the
  kinematics ignores <visual>.

  Collisions (docs/sim.md, "Link collisions"): the simulator collides each
  link's <collision>: for links 0-5 the convex hull of its visual mesh reduced
  to at most 96 vertices (meshes/puma560/collision, written by
  scripts/puma_collision_hulls.py; the full hull reaches at most 3.3 mm
  outside it), for the flange and the finger rod their cylinders. The
  planner does not read them: it checks its own capsules
  (config/manipulation.yaml).
-->
<robot name="puma560">
  <material name="puma_base"><color rgba="0.35 0.36 0.38 1"/></material>
  <material name="puma_cream"><color rgba="0.86 0.84 0.76 1"/></material>
  <material name="puma_grey"><color rgba="0.55 0.56 0.58 1"/></material>
  <material name="finger_metal"><color rgba="0.75 0.76 0.78 1"/></material>
  <link name="station">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/puma560/link0.stl"/></geometry>
      <material name="puma_base"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/puma560/collision/link0.stl"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <visual>
      <origin xyz="0 0 0.67183" rpy="1.570796 0 0"/>
      <geometry><mesh filename="meshes/puma560/link1.stl"/></geometry>
      <material name="puma_cream"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.67183" rpy="1.570796 0 0"/>
      <geometry><mesh filename="meshes/puma560/collision/link1.stl"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <visual>
      <origin xyz="0.4318 0.01035 0" rpy="1.570796 0 0"/>
      <geometry><mesh filename="meshes/puma560/link2.stl"/></geometry>
      <material name="puma_cream"/>
    </visual>
    <collision>
      <origin xyz="0.4318 0.01035 0" rpy="1.570796 0 0"/>
      <geometry><mesh filename="meshes/puma560/collision/link2.stl"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <visual>
      <origin xyz="-0.020278 -0.1397 -0.001746" rpy="-3.141593 0.046978 -3.141593"/>
      <geometry><mesh filename="meshes/puma560/link3.stl"/></geometry>
      <material name="puma_cream"/>
    </visual>
    <collision>
      <origin xyz="-0.020278 -0.1397 -0.001746" rpy="-3.141593 0.046978 -3.141593"/>
      <geometry><mesh filename="meshes/puma560/collision/link3.stl"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796 0 3.141593"/>
      <geometry><mesh filename="meshes/puma560/link4.stl"/></geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796 0 3.141593"/>
      <geometry><mesh filename="meshes/puma560/collision/link4.stl"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><mesh filename="meshes/puma560/link5.stl"/></geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.570796 0"/>
      <geometry><mesh filename="meshes/puma560/collision/link5.stl"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <!-- tool flange: 2 in disk, 45..56 mm from the wrist centre -->
    <visual>
      <origin xyz="0.0505 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0254" length="0.011"/></geometry>
      <material name="puma_grey"/>
    </visual>
    <collision>
      <origin xyz="0.0505 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.0254" length="0.011"/></geometry>
    </collision>
  </link>
  <link name="finger">
    <!-- 1/2 in finger rod from the flange to the tip-ball centre (r_f = 1.375 in) -->
    <visual>
      <origin xyz="0.08675 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.00635" length="0.0615"/></geometry>
      <material name="finger_metal"/>
    </visual>
    <collision>
      <origin xyz="0.08675 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.00635" length="0.0615"/></geometry>
    </collision>
  </link>
  <link name="fingertip"/>

  <joint name="joint1" type="revolute">
    <parent link="station"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803" upper="2.792526803" velocity="1.0" effort="100"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.67183" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.926990817" upper="0.785398163" velocity="1.0" effort="100"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.785398163" upper="3.926990817" velocity="1.0" effort="100"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 -0.1397 -0.43307" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="1.919862177" velocity="1.0" effort="20"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174532925" upper="3.316125579" velocity="1.0" effort="20"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-4.642575810" upper="4.642575810" velocity="1.0" effort="20"/>
  </joint>
  <joint name="finger_mount" type="fixed">
    <parent link="link6"/>
    <child link="finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="finger_end" type="fixed">
    <parent link="finger"/>
    <child link="fingertip"/>
    <origin xyz="0.1524 0 0" rpy="0 0 0"/>
  </joint>
</robot>
