# MuJoCo's own humanoid at its stand pose (stand_k5.yaml), pushed from behind at its torso (the
# free joint's body, which holds the chest) with half its ankle-strategy bound: `hbal info
# /usr/share/mujoco/model/humanoid/humanoid.xml --contacts left_foot,right_foot --pose stand
# --push torso` gives 127.1 N over 0.1 s (the rigid robot pivoting on the front edge of its
# soles, model/tip_bound.h), so 63.5 N between t = 0.1 s and 0.2 s. summary.json's
# pushes[0].fraction_of_bound says 0.5.
name: mujoco_humanoid_push_torso_k5
robot: /usr/share/mujoco/model/humanoid/humanoid.xml
duration: 3.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    contacts: [left_foot, right_foot]
    order: 5
pushes:
  - {body: torso, force: [63.5, 0, 0], start: 0.1, end: 0.2}
expect:
  recovered: true
  upright: true
  capture_inside: true
render: {snapshot_every: 0.2, width: 640, height: 480, video: true}
