# the robot of position_servos.xml, driven as many published humanoids ship under MuJoCo 3:
# position servos whose damping is a ratio of critical damping (dampratio, MuJoCo 3 only). its
# servos made motors (actuators: torque), its feet found from its tree (no contacts:), it stands
# 5 s at its keyframe and takes half its ankle-strategy bound at the upper torso on k = 5
# (issue 35). the bound, under 3.5.0: `hbal info tests/robots/position_servos.xml --pose stand
# --push torso --push-point 0,0,0.3` gives 179.3 N for 0.1 s. under 2.2.2 the model is one line
# of error, "needs MuJoCo 3" (tests/CMakeLists.txt expects exactly that there)
name: push_position_servos
robot: position_servos.xml
actuators: torque
duration: 5.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    order: 5
pushes:
  - {body: torso, force: [89.6, 0, 0], start: 0.1, end: 0.2, point: [0, 0, 0.3]}
expect:
  recovered: true
  upright: true
  capture_inside: true
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
