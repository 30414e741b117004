# MuJoCo's own humanoid (Debian package libmujoco-samples; 27 dof, capsule feet, no keyframe,
# springs in its joints, 5 ms steps, motors limited to ±1 of their gear): standing 5 s on the
# k = 5 controller, at the stand pose hbal builds from the model (model/stand_pose.h: soles flat
# on the floor, knees bent 0.3 rad, com over the support polygon). the contact points are the
# ends of the bottom lines of its two foot capsules (model/contact_surface.h).
name: mujoco_humanoid_stand_k5
robot: /usr/share/mujoco/model/humanoid/humanoid.xml
duration: 5.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    contacts: [left_foot, right_foot]
    order: 5
expect:
  recovered: true
  upright: true
  capture_inside: true
render: {snapshot_every: 1.0, width: 640, height: 480, video: false}
