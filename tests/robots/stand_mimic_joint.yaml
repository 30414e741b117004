# the test robot with a joint coupling (an unactuated neck that follows the waist) stands 2 s on
# its k = 2 controller: the coupling is a row of J_C in Φ and the qp, its force λ free (issue 17)
name: stand_mimic_joint
robot: mimic_joint.xml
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
  foot_tilt_max: 0.005    # rad: flat (as stand_capsule_feet.yaml)
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
