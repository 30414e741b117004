# the five-joint-leg test robot (no ankle roll: J_C of two flat soles has rank 11 of 12, issue
# 33 item 1) takes a push of half its ankle-strategy bound at its upper torso on k = 5 and stands
# still again by 5 s. the bound: `hbal info tests/robots/five_joint_legs.xml --contacts
# left_foot,right_foot --pose stand --push torso --push-point 0,0,0.3` gives 154.4 N for 0.1 s
name: push_five_joint_legs
robot: five_joint_legs.xml
duration: 5.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    contacts: [left_foot, right_foot]
    order: 5
pushes:
  - {body: torso, force: [77.2, 0, 0], start: 0.1, end: 0.2, point: [0, 0, 0.3]}
expect:
  recovered: true
  upright: true
  capture_inside: true
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
