name: anchors
robot: ../mjcf/humanoid.xml
duration: 2.0
initial_pose: &start {from: upright, com_shift: [0, 0.02, 0]}
controllers:
  - name: "oth
    nominal_pose: *start
    cfinal_q_max: t [left_foot, right_foot]
    order: 2
  - namez *feet}
