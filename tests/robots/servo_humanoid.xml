<!-- a test robot shaped the way published humanoids ship (issue 33): its joints driven by
     position servos (kp 300, kv 10, written as <general> for mujoco 2.2) with force limits
     (±40 N·m at the ankles, ±100 at hips and knees, ±30 elsewhere), its left sole 1° out of level
     and its right sole 2 mm low in qpos0 (the legs straight, knees at the end of their range), no
     floor, no keyframe, no camera, and feet named *_ankle_roll_link. six-joint legs, a torso on a
     waist pitch joint, two-joint arms, box soles 0.22 x 0.10 m, 0.2 m apart (17 actuators,
     48 kg). hand-written. -->
<mujoco model="servo_humanoid">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <general gaintype="fixed" gainprm="300" biastype="affine" biasprm="0 -300 -10"
             forcelimited="true" forcerange="-30 30" ctrllimited="true" ctrlrange="-3 3"/>
    <default class="leg"><general forcerange="-100 100"/></default>
    <default class="ankle"><general forcerange="-40 40"/></default>
    <default class="robot">
      <geom contype="0" conaffinity="1"/>
      <joint type="hinge" limited="true" range="-1 1" armature="0.01" damping="0.5"/>
      <default class="yaw"><joint axis="0 0 1"/></default>
      <default class="roll"><joint axis="1 0 0"/></default>
      <default class="pitch"><joint axis="0 1 0"/></default>
    </default>
  </default>
  <worldbody>
    <body name="base_link" pos="0 0 0.9" childclass="robot">
      <freejoint name="floating_base"/>
      <inertial pos="0 0 0.03" mass="8" diaginertia="0.062 0.036 0.079"/>
      <geom name="base" type="box" size="0.1 0.14 0.06" pos="0 0 0.03"/>
      <body name="torso_link" pos="0 0 0.1">
        <joint name="waist_pitch" class="pitch" range="-0.5 0.8"/>
        <inertial pos="0 0 0.25" mass="16" diaginertia="0.33 0.27 0.17"/>
        <geom name="torso" type="box" size="0.1 0.15 0.2" pos="0 0 0.25"/>
        <body name="l_arm_link" pos="0 0.19 0.4">
          <joint name="l_shoulder_pitch" class="pitch" range="-2 1"/>
          <inertial pos="0 0 -0.13" mass="1.2" diaginertia="0.008 0.008 0.001"/>
          <geom name="l_upper_arm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.26"/>
          <body name="l_forearm_link" pos="0 0 -0.28">
            <joint name="l_elbow" class="pitch" range="-2 0.3"/>
            <inertial pos="0 0 -0.12" mass="0.8" diaginertia="0.004 0.004 0.0005"/>
            <geom name="l_forearm" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.24"/>
          </body>
        </body>
        <body name="r_arm_link" pos="0 -0.19 0.4">
          <joint name="r_shoulder_pitch" class="pitch" range="-2 1"/>
          <inertial pos="0 0 -0.13" mass="1.2" diaginertia="0.008 0.008 0.001"/>
          <geom name="r_upper_arm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.26"/>
          <body name="r_forearm_link" pos="0 0 -0.28">
            <joint name="r_elbow" class="pitch" range="-2 0.3"/>
            <inertial pos="0 0 -0.12" mass="0.8" diaginertia="0.004 0.004 0.0005"/>
            <geom name="r_forearm" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.24"/>
          </body>
        </body>
      </body>
      <body name="l_hip_link" pos="0 0.1 0">
        <joint name="l_hip_yaw" class="yaw"/>
        <joint name="l_hip_roll" class="roll"/>
        <joint name="l_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.2" mass="6" diaginertia="0.08 0.08 0.0075"/>
        <geom name="l_thigh" type="capsule" size="0.05" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="l_knee_link" pos="0 0 -0.4">
          <joint name="l_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.04 0.002"/>
          <geom name="l_shin" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.33"/>
          <body name="l_ankle_roll_link" pos="0 0 -0.4">
            <joint name="l_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="l_ankle_roll" class="roll" range="-0.5 0.5"/>
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <!-- 1° out of level: the toe 3.8 mm above the heel -->
            <geom name="l_sole" type="box" size="0.11 0.05 0.015" pos="0.04 0 -0.055"
                  euler="0 -0.0175 0"/>
          </body>
        </body>
      </body>
      <body name="r_hip_link" pos="0 -0.1 0">
        <joint name="r_hip_yaw" class="yaw"/>
        <joint name="r_hip_roll" class="roll"/>
        <joint name="r_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.2" mass="6" diaginertia="0.08 0.08 0.0075"/>
        <geom name="r_thigh" type="capsule" size="0.05" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="r_knee_link" pos="0 0 -0.4">
          <joint name="r_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.04 0.002"/>
          <geom name="r_shin" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.33"/>
          <body name="r_ankle_roll_link" pos="0 0 -0.4">
            <joint name="r_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="r_ankle_roll" class="roll" range="-0.5 0.5"/>
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <!-- 2 mm lower than the left sole -->
            <geom name="r_sole" type="box" size="0.11 0.05 0.015" pos="0.04 0 -0.057"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="waist_pitch" joint="waist_pitch"/>
    <general name="l_shoulder_pitch" joint="l_shoulder_pitch"/>
    <general name="l_elbow" joint="l_elbow"/>
    <general name="r_shoulder_pitch" joint="r_shoulder_pitch"/>
    <general name="r_elbow" joint="r_elbow"/>
    <general name="l_hip_yaw" joint="l_hip_yaw" class="leg"/>
    <general name="l_hip_roll" joint="l_hip_roll" class="leg"/>
    <general name="l_hip_pitch" joint="l_hip_pitch" class="leg"/>
    <general name="l_knee" joint="l_knee" class="leg"/>
    <general name="l_ankle_pitch" joint="l_ankle_pitch" class="ankle"/>
    <general name="l_ankle_roll" joint="l_ankle_roll" class="ankle"/>
    <general name="r_hip_yaw" joint="r_hip_yaw" class="leg"/>
    <general name="r_hip_roll" joint="r_hip_roll" class="leg"/>
    <general name="r_hip_pitch" joint="r_hip_pitch" class="leg"/>
    <general name="r_knee" joint="r_knee" class="leg"/>
    <general name="r_ankle_pitch" joint="r_ankle_pitch" class="ankle"/>
    <general name="r_ankle_roll" joint="r_ankle_roll" class="ankle"/>
  </actuator>
</mujoco>
