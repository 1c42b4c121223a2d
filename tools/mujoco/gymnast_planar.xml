<!--
  tools/mujoco/gymnast_planar.xml - a planar gymnast-mat model for MuJoCo,
  built to have the structure (and so the cost) of the landing core's model 3,
  for the side-by-side speed comparison of `make bench-mujoco`
  (tools/mujoco/bench_mujoco.c, docs/PERFORMANCE.md). A test tool: the
  product never links MuJoCo.

  Same structure as core/gm_model.h:
    - 7 segments (Mills 2005, docs/MODEL.md §2): toes (lower foot), foot, shank,
      thigh, trunk+head, upper arm, forearm+hand; the elbow is rigid (the
      core holds it at the trial's angle), so 6 bodies move;
    - a floating planar base at the MP joint (slide x, slide z, hinge y) and
      hinges at MP, ankle, knee, hip, shoulder: 8 dof (the core's q);
    - wobbling masses (shank, thigh, trunk soft tissue) as child bodies on
      slide x / slide z / hinge y joints with springs and dampers: 9 dof
      (linear springs; the core's are cubic);
    - the mat as 3 columns (under heel, MP and toe tip) of 2 layer masses on
      slide joints with the Table 6.3 springs: 6 dof;  nv = 23;
    - 3 foot contact points (spheres) on the columns' top layers, the top
      mat spring as the contact's stiffness/damping (solref < 0: k, c);
    - 8 actuators (extensor + flexor at ankle, knee, hip, shoulder), the MP
      spring-damper, joint range stops;
    - RK4 at 0.5 ms (the harness also times MuJoCo's default Euler).
  Masses, lengths and inertias are the thesis's (Table 4.2 / Appendix D,
  docs/MODEL.md §2). Not the same physics in every detail (MuJoCo's soft
  contact and linear springs, no muscle model): the same size of problem.
-->
<mujoco model="gymnast-mat planar (landing core model 3, for timing)">
  <compiler angle="degree" inertiafromgeom="false"/>
  <option timestep="0.0005" integrator="RK4" gravity="0 0 -9.81"/>
  <default>
    <joint limited="false" armature="0"/>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.7 1"/>
  </default>
  <worldbody>
    <!-- the mat: 3 columns of 2 layers; bottom spring 928120 N/m, middle 57530 N/m;
         layer masses 3.67 and 2.44 kg split over the columns -->
    <body name="col_heel_bottom" pos="-0.151 0 -0.10">
      <joint name="col_heel_bottom" type="slide" axis="0 0 1" stiffness="928120" damping="290"/>
      <inertial pos="0 0 0" mass="1.2233" diaginertia="0.01 0.01 0.01"/>
      <body name="col_heel_top" pos="0 0 0.09">
        <joint name="col_heel_top" type="slide" axis="0 0 1" stiffness="57530" damping="430"/>
        <inertial pos="0 0 0" mass="0.8133" diaginertia="0.01 0.01 0.01"/>
        <geom name="mat_heel" type="box" size="0.04 0.3 0.01" contype="0" conaffinity="1" condim="3"
              friction="1 0.005 0.0001" solref="-61080 -350"/>
      </body>
    </body>
    <body name="col_mp_bottom" pos="0 0 -0.10">
      <joint name="col_mp_bottom" type="slide" axis="0 0 1" stiffness="928120" damping="290"/>
      <inertial pos="0 0 0" mass="1.2233" diaginertia="0.01 0.01 0.01"/>
      <body name="col_mp_top" pos="0 0 0.09">
        <joint name="col_mp_top" type="slide" axis="0 0 1" stiffness="57530" damping="430"/>
        <inertial pos="0 0 0" mass="0.8133" diaginertia="0.01 0.01 0.01"/>
        <geom name="mat_mp" type="box" size="0.04 0.3 0.01" contype="0" conaffinity="1" condim="3"
              friction="1 0.005 0.0001" solref="-61080 -350"/>
      </body>
    </body>
    <body name="col_toe_bottom" pos="0.063 0 -0.10">
      <joint name="col_toe_bottom" type="slide" axis="0 0 1" stiffness="928120" damping="290"/>
      <inertial pos="0 0 0" mass="1.2233" diaginertia="0.01 0.01 0.01"/>
      <body name="col_toe_top" pos="0 0 0.09">
        <joint name="col_toe_top" type="slide" axis="0 0 1" stiffness="57530" damping="430"/>
        <inertial pos="0 0 0" mass="0.8133" diaginertia="0.01 0.01 0.01"/>
        <geom name="mat_toe" type="box" size="0.04 0.3 0.01" contype="0" conaffinity="1" condim="3"
              friction="1 0.005 0.0001" solref="-61080 -350"/>
      </body>
    </body>

    <!-- the gymnast: the floating base is the toes, at the MP joint, 2 cm above the mat -->
    <body name="toes" pos="0 0 0.03">
      <joint name="base_x" type="slide" axis="1 0 0"/>
      <joint name="base_z" type="slide" axis="0 0 1"/>
      <joint name="base_rot" type="hinge" axis="0 1 0"/>
      <inertial pos="0.025 0 0" mass="0.28" diaginertia="0.000115 0.000115 0.000115"/>
      <geom name="toe_tip" type="sphere" pos="0.063 0 -0.01" size="0.01" contype="1" conaffinity="0" condim="3"/>
      <geom name="mp_point" type="sphere" pos="0 0 -0.01" size="0.01" contype="1" conaffinity="0" condim="3"/>
      <body name="foot" pos="0 0 0">
        <joint name="mp" type="hinge" axis="0 1 0" stiffness="12" damping="0.5" limited="true" range="-30 40"/>
        <inertial pos="-0.081 0 0.02" mass="2.27" diaginertia="0.003 0.003 0.003"/>
        <geom name="heel" type="sphere" pos="-0.151 0 -0.01" size="0.01" contype="1" conaffinity="0" condim="3"/>
        <body name="shank" pos="-0.101 0 0.070" euler="0 -10 0">
          <joint name="ankle" type="hinge" axis="0 1 0" limited="true" range="-60 50"/>
          <inertial pos="0 0 0.221" mass="2.91" diaginertia="0.048 0.048 0.048"/>
          <body name="shank_wobble" pos="0 0 0.189">
            <joint name="shank_wob_x" type="slide" axis="1 0 0" stiffness="20000" damping="280"/>
            <joint name="shank_wob_z" type="slide" axis="0 0 1" stiffness="20000" damping="280"/>
            <joint name="shank_wob_r" type="hinge" axis="0 1 0" stiffness="200" damping="5"/>
            <inertial pos="0 0 0" mass="6.63" diaginertia="0.098 0.098 0.098"/>
          </body>
          <body name="thigh" pos="0 0 0.442" euler="0 25 0">
            <joint name="knee" type="hinge" axis="0 1 0" limited="true" range="-140 5"/>
            <inertial pos="0 0 0.1985" mass="2.99" diaginertia="0.040 0.040 0.040"/>
            <body name="thigh_wobble" pos="0 0 0.162">
              <joint name="thigh_wob_x" type="slide" axis="1 0 0" stiffness="40000" damping="560"/>
              <joint name="thigh_wob_z" type="slide" axis="0 0 1" stiffness="40000" damping="560"/>
              <joint name="thigh_wob_r" type="hinge" axis="0 1 0" stiffness="400" damping="10"/>
              <inertial pos="0 0 0" mass="16.08" diaginertia="0.112 0.112 0.112"/>
            </body>
            <body name="trunk" pos="0 0 0.397" euler="0 -40 0">
              <joint name="hip" type="hinge" axis="0 1 0" limited="true" range="-135 20"/>
              <inertial pos="0 0 0.436" mass="7.01" diaginertia="0.223 0.223 0.223"/>
              <body name="trunk_wobble" pos="0 0 0.344">
                <joint name="trunk_wob_x" type="slide" axis="1 0 0" stiffness="60000" damping="700"/>
                <joint name="trunk_wob_z" type="slide" axis="0 0 1" stiffness="60000" damping="700"/>
                <joint name="trunk_wob_r" type="hinge" axis="0 1 0" stiffness="600" damping="15"/>
                <inertial pos="0 0 0" mass="30.41" diaginertia="1.804 1.804 1.804"/>
              </body>
              <body name="upper_arm" pos="0 0 0.530" euler="0 60 0">
                <joint name="shoulder" type="hinge" axis="0 1 0" limited="true" range="-190 70"/>
                <inertial pos="0 0 -0.111" mass="5.52" diaginertia="0.0175 0.0175 0.0175"/>
                <!-- the elbow is rigid at the trial's angle (180 deg: straight) -->
                <body name="forearm" pos="0 0 -0.272">
                  <inertial pos="0 0 -0.171" mass="4.10" diaginertia="0.030 0.030 0.030"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="ankle_ext" joint="ankle" gear="1" ctrllimited="true" ctrlrange="0 300"/>
    <motor name="ankle_flex" joint="ankle" gear="-1" ctrllimited="true" ctrlrange="0 300"/>
    <motor name="knee_ext" joint="knee" gear="1" ctrllimited="true" ctrlrange="0 600"/>
    <motor name="knee_flex" joint="knee" gear="-1" ctrllimited="true" ctrlrange="0 300"/>
    <motor name="hip_ext" joint="hip" gear="1" ctrllimited="true" ctrlrange="0 600"/>
    <motor name="hip_flex" joint="hip" gear="-1" ctrllimited="true" ctrlrange="0 300"/>
    <motor name="shoulder_ext" joint="shoulder" gear="1" ctrllimited="true" ctrlrange="0 300"/>
    <motor name="shoulder_flex" joint="shoulder" gear="-1" ctrllimited="true" ctrlrange="0 300"/>
  </actuator>
</mujoco>
