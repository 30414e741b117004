# paper IV-C-2 on the paper-class robot (mjcf/humanoid_paper.xml, docs/robot_designs.md):
# the upper torso bent 0.5 rad forward, k = 2. paper: cannot reach it. ours reaches it, on every
# robot and at every angle from 0.3 to 1.0 rad (docs/robot_designs.md): eq. (31) tracks every
# joint to the target whatever k, and without that tracking (w_a 1e-3) it falls at 0.35 s.
# no reading of eq. (31)'s θ_ref (reference_pose: nominal, initial, paths of 0.5-2 s) with W_a
# 1, 0.3 or 0.1 gives the paper's four transition outcomes together (studies/reference_pose.yaml,
# docs/results.md "The eighth outcome"), so this keeps the paper's weights and θ_ref = nominal
name: paper_torso_forward_k2
robot: ../../mjcf/humanoid_paper.xml
duration: 4.0
initial_pose: upright
controllers:
  - name: torso_forward
    nominal_pose: {from: upright, torso_pitch: 0.5}
    contacts: [left_foot, right_foot]
    order: 2
expect:
  recovered: true         # still, flat and capture point inside over the last 0.5 s (docs/results.md)
  upright: true
  capture_inside: true    # the com's capture point stays inside the support polygon
  final_com_error_max: 0.01     # m: the paper's "reached" (within 1 cm)
  final_joint_error_max: 0.05   # rad: every hinge within 3° of the target pose
render: {snapshot_every: 0.4, width: 640, height: 480, video: true}
