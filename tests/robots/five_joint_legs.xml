<!-- a test robot whose legs have five joints each (hip yaw, roll, pitch, knee, ankle pitch; no
     ankle roll), as many published humanoids: with both soles flat the two feet's contact rows
     are dependent (J_C has rank 11 of 12, issue 33 item 1). a pelvis, a torso on a waist pitch
     joint, two arms of two joints and box soles 0.22 x 0.10 m, 0.2 m apart (15 actuators,
     48 kg). hand-written; no keyframe: its scenarios stand on the generated stand pose. -->
<mujoco model="five_joint_legs">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <motor gear="1" ctrllimited="false"/>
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
        <inertial pos="0 0 0.25" mass="16" diaginertia="0.33 0.27 0.17"/>
        <geom name="torso" type="box" size="0.1 0.15 0.2" pos="0 0 0.25"/>
        <body name="left_arm" pos="0 0.19 0.4">
          <joint name="left_shoulder" class="pitch" range="-2 1"/>
          <inertial pos="0 0 -0.13" mass="1.2" diaginertia="0.008 0.008 0.001"/>
          <geom name="left_upper_arm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.26"/>
          <body name="left_forearm" pos="0 0 -0.28">
            <joint name="left_elbow" class="pitch" range="-2 0.3"/>
            <inertial pos="0 0 -0.12" mass="0.8" diaginertia="0.004 0.004 0.0005"/>
            <geom name="left_forearm" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.24"/>
          </body>
        </body>
        <body name="right_arm" pos="0 -0.19 0.4">
          <joint name="right_shoulder" class="pitch" range="-2 1"/>
          <inertial pos="0 0 -0.13" mass="1.2" diaginertia="0.008 0.008 0.001"/>
          <geom name="right_upper_arm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.26"/>
          <body name="right_forearm" pos="0 0 -0.28">
            <joint name="right_elbow" class="pitch" range="-2 0.3"/>
            <inertial pos="0 0 -0.12" mass="0.8" diaginertia="0.004 0.004 0.0005"/>
            <geom name="right_forearm" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.24"/>
          </body>
        </body>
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
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <geom name="left_sole" type="box" size="0.11 0.05 0.015" pos="0.04 0 -0.055"/>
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
            <inertial pos="0.04 0 -0.05" mass="1" diaginertia="0.001 0.004 0.004"/>
            <geom name="right_sole" type="box" size="0.11 0.05 0.015" pos="0.04 0 -0.055"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="waist" joint="waist"/>
    <motor name="left_shoulder" joint="left_shoulder"/>
    <motor name="left_elbow" joint="left_elbow"/>
    <motor name="right_shoulder" joint="right_shoulder"/>
    <motor name="right_elbow" joint="right_elbow"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw"/>
    <motor name="left_hip_roll" joint="left_hip_roll"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch"/>
    <motor name="left_knee" joint="left_knee"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw"/>
    <motor name="right_hip_roll" joint="right_hip_roll"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch"/>
    <motor name="right_knee" joint="right_knee"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch"/>
  </actuator>
</mujoco>
