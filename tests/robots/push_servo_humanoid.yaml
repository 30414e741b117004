# the test robot shaped as published humanoids ship (servo_humanoid.xml, see
# stand_servo_humanoid.yaml) takes a push of half its ankle-strategy bound at its upper torso on
# k = 5, within its servos' force limits (issue 33). the bound: `hbal info
# tests/robots/servo_humanoid.xml --pose stand --push torso_link --push-point 0,0,0.3` gives
# 154.4 N for 0.1 s
name: push_servo_humanoid
robot: servo_humanoid.xml
actuators: torque
duration: 5.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    order: 5
pushes:
  - {body: torso_link, force: [77.2, 0, 0], start: 0.1, end: 0.2, point: [0, 0, 0.3]}
expect:
  recovered: true
  upright: true
  capture_inside: true
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
