# the five-joint-leg test robot (no ankle roll: J_C of two flat soles has rank 11 of 12, issue
# 33 item 1) stands 5 s on its generated stand pose, k = 5
name: stand_five_joint_legs
robot: five_joint_legs.xml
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
  foot_tilt_max: 0.005    # rad: flat (the other test robots' soles settle to 1-2 mrad)
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
