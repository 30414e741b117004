name: anchors
robot: ../mjcf/humanoid.xml
duration: 2.0
initial_pose: &start {from: upright, com_shift: [0, 0.02, 0]}
controllers:
  - name: both
    nominal_pose: *start
    contacts: &feet [left_foot, right_foot]
    order: 2
  - name: again
    nominal_pose: upright
    contacts: *feet
    order: 2
pushes:
  - &push {body: chest, force: [100, 0, 0], start: 0.1, end: 0.2}
expect: {upright: true, final_support: *feet}
