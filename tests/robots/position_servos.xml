<!-- tests/robots/capsule_feet.xml's robot driven as the published humanoids are: position
     servos (kp 300 N m/rad) whose damping is given as a ratio of critical damping
     (dampratio, MuJoCo 3 only). for the version tests: under MuJoCo 3 it loads
     (tests/cli/mujoco3_model_test.sh); under 2.2.2 it is the one-line error "needs MuJoCo 3".
     under 3.x it stands and takes a push with its servos made motors (push_position_servos.yaml,
     actuators: torque). -->
<mujoco model="position_servos">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <position kp="300" dampratio="1" ctrllimited="false"/>
    <default class="robot">
      <geom contype="0" conaffinity="1"/>
      <joint type="hinge" limited="true" range="-1 1" armature="0.01" damping="0"/>
      <default class="yaw"><joint axis="0 0 1"/></default>
      <default class="roll"><joint axis="1 0 0"/></default>
      <default class="pitch"><joint axis="0 1 0"/></default>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1" contype="1" conaffinity="1"/>
    <body name="pelvis" pos="0 0 0.9" childclass="robot">
      <freejoint name="root"/>
      <inertial pos="0 0 0.03" mass="8" diaginertia="0.062 0.036 0.079"/>
      <geom name="pelvis" type="box" size="0.1 0.14 0.06" pos="0 0 0.03"/>
      <body name="torso" pos="0 0 0.1">
        <joint name="waist" class="pitch" range="-0.5 0.8"/>
        <inertial pos="0 0 0.25" mass="20" diaginertia="0.417 0.333 0.217"/>
        <geom name="torso" type="box" size="0.1 0.15 0.2" pos="0 0 0.25"/>
      </body>
      <body name="left_thigh" pos="0 0.1 0">
        <joint name="left_hip_yaw" class="yaw"/>
        <joint name="left_hip_roll" class="roll"/>
        <joint name="left_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.2" mass="6" diaginertia="0.08 0.08 0.0075"/>
        <geom name="left_thigh" type="capsule" size="0.05" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="left_shin" pos="0 0 -0.4">
          <joint name="left_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.04 0.002"/>
          <geom name="left_shin" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.33"/>
          <body name="left_foot" pos="0 0 -0.4">
            <joint name="left_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="left_ankle_roll" class="roll" range="-0.5 0.5"/>
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <!-- two capsules along x, 6 cm apart: a sole of 4 points, their bottoms' ends -->
            <geom name="left_foot_inner" type="capsule" size="0.02"
                  fromto="-0.06 -0.03 -0.05 0.14 -0.03 -0.05"/>
            <geom name="left_foot_outer" type="capsule" size="0.02"
                  fromto="-0.06 0.03 -0.05 0.14 0.03 -0.05"/>
          </body>
        </body>
      </body>
      <body name="right_thigh" pos="0 -0.1 0">
        <joint name="right_hip_yaw" class="yaw"/>
        <joint name="right_hip_roll" class="roll"/>
        <joint name="right_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.2" mass="6" diaginertia="0.08 0.08 0.0075"/>
        <geom name="right_thigh" type="capsule" size="0.05" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="right_shin" pos="0 0 -0.4">
          <joint name="right_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.2" mass="3" diaginertia="0.04 0.04 0.002"/>
          <geom name="right_shin" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.33"/>
          <body name="right_foot" pos="0 0 -0.4">
            <joint name="right_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="right_ankle_roll" class="roll" range="-0.5 0.5"/>
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <!-- two capsules along x, 6 cm apart: a sole of 4 points, their bottoms' ends -->
            <geom name="right_foot_inner" type="capsule" size="0.02"
                  fromto="-0.06 0.03 -0.05 0.14 0.03 -0.05"/>
            <geom name="right_foot_outer" type="capsule" size="0.02"
                  fromto="-0.06 -0.03 -0.05 0.14 -0.03 -0.05"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="waist" joint="waist"/>
    <position name="left_hip_yaw" joint="left_hip_yaw"/>
    <position name="left_hip_roll" joint="left_hip_roll"/>
    <position name="left_hip_pitch" joint="left_hip_pitch"/>
    <position name="left_knee" joint="left_knee"/>
    <position name="left_ankle_pitch" joint="left_ankle_pitch"/>
    <position name="left_ankle_roll" joint="left_ankle_roll"/>
    <position name="right_hip_yaw" joint="right_hip_yaw"/>
    <position name="right_hip_roll" joint="right_hip_roll"/>
    <position name="right_hip_pitch" joint="right_hip_pitch"/>
    <position name="right_knee" joint="right_knee"/>
    <position name="right_ankle_pitch" joint="right_ankle_pitch"/>
    <position name="right_ankle_roll" joint="right_ankle_roll"/>
  </actuator>
  <keyframe>
    <key name="stand" qpos="0 0 0.860415 1 0 0 0 0 0 0 -0.15 0.3 -0.15 0 0 0 -0.15 0.3 -0.15 0"/>
  </keyframe>
</mujoco>
