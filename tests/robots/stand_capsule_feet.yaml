# the capsule-footed test robot (two capsules per foot: soles of 4 points) stands 2 s on
# its k = 2 controller (issue 17: a robot whose feet are not boxes)
name: stand_capsule_feet
robot: capsule_feet.xml
duration: 2.0
initial_pose: stand
controllers:
  - name: balance
    nominal_pose: stand
    contacts: [left_foot, right_foot]
    order: 2
expect:
  recovered: true
  upright: true
  capture_inside: true
  foot_tilt_max: 0.005    # rad: flat (measured 1.0 mrad as the soft contacts settle)
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
