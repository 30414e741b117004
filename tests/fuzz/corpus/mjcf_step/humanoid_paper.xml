<!--
  the project's humanoid (robot A's tree, de Leva segments scaled to height and mass),
  written by: hbal robot --foot-length 0.29 --stance 0.3 -o mjcf/humanoid_paper.xml
  design: height=1.6 mass=60 foot_length=0.29 foot_width=0.1 heel=0.06 stance=0.3 knee_bend=0.3
  mjcf/README.md describes robot A, the same model at the default design.
-->
<mujoco model="humanoid">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <statistic center="0 0 0.8" extent="1.8"/>

  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.01"/>
    <quality shadowsize="2048"/>
    <global offwidth="640" offheight="480"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.45 0.6 0.8" rgb2="0.05 0.05 0.1"
             width="512" height="512"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.22 0.25 0.28"
             rgb2="0.34 0.37 0.4" width="512" height="512" mark="edge" markrgb="0.5 0.5 0.5"/>
    <material name="floor" texture="checker" texrepeat="8 8" texuniform="true" reflectance="0"/>
    <material name="trunk" rgba="0.9 0.5 0.15 1"/>
    <material name="limb" rgba="0.25 0.55 0.9 1"/>
    <material name="skin" rgba="0.95 0.78 0.62 1"/>
    <material name="shoe" rgba="0.85 0.2 0.2 1"/>
  </asset>

  <default>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <motor gear="1" ctrllimited="false"/>
    <default class="robot">
      <geom contype="0" conaffinity="1" material="limb"/>
      <default class="hinge">
        <joint type="hinge" limited="true" armature="0.01" damping="0" stiffness="0"
               frictionloss="0"/>
        <default class="yaw"><joint axis="0 0 1"/></default>
        <default class="roll"><joint axis="1 0 0"/></default>
        <default class="pitch"><joint axis="0 1 0"/></default>
      </default>
      <default class="trunk"><geom type="box" material="trunk"/></default>
      <default class="limb"><geom type="capsule"/></default>
      <default class="skin"><geom type="capsule" material="skin"/></default>
      <default class="sole">
        <geom type="box" size="0.145 0.05 0.025" pos="0.085 0 -0.04" material="shoe"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="key" directional="true" castshadow="true" pos="2 -2 4" dir="-0.4 0.4 -1"
           diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" directional="true" castshadow="false" pos="-2 2 4" dir="0.4 -0.3 -1"
           diffuse="0.3 0.3 0.3" specular="0 0 0"/>
    <geom name="floor" type="plane" size="20 20 0.1" material="floor" contype="1"
          conaffinity="1"/>
    <camera name="side" mode="trackcom" pos="0 -3 1" xyaxes="1 0 0 0 0.0665 0.9978"/>
    <camera name="front" mode="trackcom" pos="3 0 1" xyaxes="0 1 0 -0.0665 0 0.9978"/>

    <!-- origin of pelvis = hip joint centres mid-point; soles 3 mm up at qpos0 -->
    <body name="pelvis" pos="0 0 0.855" childclass="robot">
      <freejoint name="root"/>
      <inertial pos="0 0 0.05202" mass="6.702" diaginertia="0.045448 0.036481 0.041404"/>
      <geom name="pelvis" class="trunk" size="0.08 0.19 0.075" pos="0 0 0.05"/>

      <body name="left_thigh" pos="0 0.15 0">
        <joint name="left_hip_yaw" class="yaw" range="-0.7 0.8"/>
        <joint name="left_hip_roll" class="roll" range="-0.5 0.8"/>
        <joint name="left_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.15889" mass="8.496" diaginertia="0.138448 0.138448 0.028397"/>
        <geom name="left_thigh" class="limb" size="0.06" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="left_shin" pos="0 0 -0.38801">
          <joint name="left_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.17785" mass="2.598" diaginertia="0.026875 0.025625 0.004385"/>
          <geom name="left_shin" class="limb" size="0.045" fromto="0 0 -0.02 0 0 -0.33"/>
          <!-- origin of foot = ankle joint -->
          <body name="left_foot" pos="0 0 -0.39885">
            <joint name="left_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="left_ankle_roll" class="roll" range="-0.6 0.4"/>
            <inertial pos="0.04472 0 -0.04" mass="0.822" diaginertia="0.000711 0.002776 0.003055"/>
            <geom name="left_foot_sole" class="sole"/>
          </body>
        </body>
      </body>
      <body name="right_thigh" pos="0 -0.15 0">
        <joint name="right_hip_yaw" class="yaw" range="-0.8 0.7"/>
        <joint name="right_hip_roll" class="roll" range="-0.8 0.5"/>
        <joint name="right_hip_pitch" class="pitch" range="-2 0.5"/>
        <inertial pos="0 0 -0.15889" mass="8.496" diaginertia="0.138448 0.138448 0.028397"/>
        <geom name="right_thigh" class="limb" size="0.06" fromto="0 0 -0.03 0 0 -0.36"/>
        <body name="right_shin" pos="0 0 -0.38801">
          <joint name="right_knee" class="pitch" range="0 2.3"/>
          <inertial pos="0 0 -0.17785" mass="2.598" diaginertia="0.026875 0.025625 0.004385"/>
          <geom name="right_shin" class="limb" size="0.045" fromto="0 0 -0.02 0 0 -0.33"/>
          <!-- origin of foot = ankle joint -->
          <body name="right_foot" pos="0 0 -0.39885">
            <joint name="right_ankle_pitch" class="pitch" range="-0.8 0.6"/>
            <joint name="right_ankle_roll" class="roll" range="-0.4 0.6"/>
            <inertial pos="0.04472 0 -0.04" mass="0.822" diaginertia="0.000711 0.002776 0.003055"/>
            <geom name="right_foot_sole" class="sole"/>
          </body>
        </body>
      </body>

      <!-- origin of chest = waist joint at the omphalion -->
      <body name="chest" pos="0 0 0.1339">
        <joint name="waist_yaw" class="yaw" range="-0.8 0.8"/>
        <joint name="waist_roll" class="roll" range="-0.5 0.5"/>
        <joint name="waist_pitch" class="pitch" range="-0.5 1"/>
        <inertial pos="0 0 0.20724" mass="19.374" diaginertia="0.401859 0.296709 0.186516"/>
        <geom name="chest" class="trunk" size="0.095 0.125 0.175" pos="0 0 0.18"/>
        <body name="head" pos="0 0 0.39">
          <joint name="neck_yaw" class="yaw" range="-1.2 1.2"/>
          <joint name="neck_roll" class="roll" range="-0.6 0.6"/>
          <joint name="neck_pitch" class="pitch" range="-1 0.9"/>
          <inertial pos="0 0 0.11259" mass="4.164" diaginertia="0.019048 0.02055 0.014149"/>
          <geom name="neck" class="skin" size="0.04" fromto="0 0 -0.03 0 0 0.05"/>
          <geom name="head" type="sphere" size="0.1" pos="0 0 0.12424" material="skin"/>
        </body>
        <body name="left_upper_arm" pos="0 0.17 0.325">
          <joint name="left_shoulder_pitch" class="pitch" range="-3 1"/>
          <joint name="left_shoulder_roll" class="roll" range="-0.5 3"/>
          <joint name="left_shoulder_yaw" class="yaw" range="-1.4 1.4"/>
          <inertial pos="0 0 -0.14943" mass="1.626" diaginertia="0.008852 0.007886 0.002721"/>
          <geom name="left_upper_arm" class="limb" size="0.04" fromto="0 0 0 0 0 -0.23"/>
          <body name="left_forearm" pos="0 0 -0.25889">
            <joint name="left_elbow" class="pitch" range="-2.5 0"/>
            <inertial pos="0 0 -0.11303" mass="0.972" diaginertia="0.004522 0.004169 0.000869"/>
            <geom name="left_forearm" class="limb" size="0.033" fromto="0 0 0 0 0 -0.22"/>
            <body name="left_hand" pos="0 0 -0.24712">
              <joint name="left_wrist_yaw" class="yaw" range="-1.3 1.3"/>
              <joint name="left_wrist_pitch" class="pitch" range="-0.4 0.6"/>
              <joint name="left_wrist_roll" class="roll" range="-1.3 1.1"/>
              <inertial pos="0 0 -0.06258" mass="0.366" diaginertia="0.000906 0.000604 0.000369"/>
              <geom name="left_hand" class="skin" size="0.03" fromto="0 0 -0.02 0 0 -0.11"/>
            </body>
          </body>
        </body>
        <body name="right_upper_arm" pos="0 -0.17 0.325">
          <joint name="right_shoulder_pitch" class="pitch" range="-3 1"/>
          <joint name="right_shoulder_roll" class="roll" range="-3 0.5"/>
          <joint name="right_shoulder_yaw" class="yaw" range="-1.4 1.4"/>
          <inertial pos="0 0 -0.14943" mass="1.626" diaginertia="0.008852 0.007886 0.002721"/>
          <geom name="right_upper_arm" class="limb" size="0.04" fromto="0 0 0 0 0 -0.23"/>
          <body name="right_forearm" pos="0 0 -0.25889">
            <joint name="right_elbow" class="pitch" range="-2.5 0"/>
            <inertial pos="0 0 -0.11303" mass="0.972" diaginertia="0.004522 0.004169 0.000869"/>
            <geom name="right_forearm" class="limb" size="0.033" fromto="0 0 0 0 0 -0.22"/>
            <body name="right_hand" pos="0 0 -0.24712">
              <joint name="right_wrist_yaw" class="yaw" range="-1.3 1.3"/>
              <joint name="right_wrist_pitch" class="pitch" range="-0.4 0.6"/>
              <joint name="right_wrist_roll" class="roll" range="-1.1 1.3"/>
              <inertial pos="0 0 -0.06258" mass="0.366" diaginertia="0.000906 0.000604 0.000369"/>
              <geom name="right_hand" class="skin" size="0.03" fromto="0 0 -0.02 0 0 -0.11"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="left_hip_yaw" joint="left_hip_yaw"/>
    <motor name="left_hip_roll" joint="left_hip_roll"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch"/>
    <motor name="left_knee" joint="left_knee"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw"/>
    <motor name="right_hip_roll" joint="right_hip_roll"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch"/>
    <motor name="right_knee" joint="right_knee"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll"/>
    <motor name="waist_yaw" joint="waist_yaw"/>
    <motor name="waist_roll" joint="waist_roll"/>
    <motor name="waist_pitch" joint="waist_pitch"/>
    <motor name="neck_yaw" joint="neck_yaw"/>
    <motor name="neck_roll" joint="neck_roll"/>
    <motor name="neck_pitch" joint="neck_pitch"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch"/>
    <motor name="left_shoulder_roll" joint="left_shoulder_roll"/>
    <motor name="left_shoulder_yaw" joint="left_shoulder_yaw"/>
    <motor name="left_elbow" joint="left_elbow"/>
    <motor name="left_wrist_yaw" joint="left_wrist_yaw"/>
    <motor name="left_wrist_pitch" joint="left_wrist_pitch"/>
    <motor name="left_wrist_roll" joint="left_wrist_roll"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch"/>
    <motor name="right_shoulder_roll" joint="right_shoulder_roll"/>
    <motor name="right_shoulder_yaw" joint="right_shoulder_yaw"/>
    <motor name="right_elbow" joint="right_elbow"/>
    <motor name="right_wrist_yaw" joint="right_wrist_yaw"/>
    <motor name="right_wrist_pitch" joint="right_wrist_pitch"/>
    <motor name="right_wrist_roll" joint="right_wrist_roll"/>
  </actuator>

  <keyframe>
    <!-- pos, quat wxyz; legs l/r (hip y r p, knee, ankle p r); waist y r p; neck y r p;
         arms l/r (shoulder p r y, elbow, wrist y p r) -->
    <key name="upright" qpos="-0.0006 0 0.837681 1 0 0 0
      0 0 -0.0434 0.3 -0.2566 0 0 0 -0.0434 0.3 -0.2566 0
      0 0 0 0 0 0
      0 0.1 0 -0.3 0 0 0 0 -0.1 0 -0.3 0 0 0"/>
  </keyframe>
</mujoco>
