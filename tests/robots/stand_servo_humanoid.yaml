# the test robot shaped as published humanoids ship (servo_humanoid.xml: position servos with
# force limits, a sole 1° out of level and one 2 mm low, no floor, keyframe, camera or foot
# names): its servos made motors (actuators: torque), its feet found from its tree (no
# contacts:), its stand pose levelling the soles, a floor added; it stands 5 s on k = 5 (issue 33)
name: stand_servo_humanoid
robot: servo_humanoid.xml
actuators: torque
duration: 5.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    order: 5
expect:
  recovered: true
  upright: true
  capture_inside: true
  foot_tilt_max: 0.005    # rad: flat (the other test robots' soles settle to 1-2 mrad)
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
