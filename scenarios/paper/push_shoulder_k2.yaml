# paper IV-C-1 on the paper-class robot (mjcf/humanoid_paper.xml, docs/robot_designs.md):
# 200 N from the back at the right shoulder, k = 2. paper: loses flat contact and falls.
name: paper_push_shoulder_k2
robot: ../../mjcf/humanoid_paper.xml
duration: 3.0
initial_pose: upright
controllers:
  - name: balance
    nominal_pose: upright
    contacts: [left_foot, right_foot]
    order: 2
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2, point: [0, -0.17, 0.325]}
expect:
  # the soles tilt off flat at 0.26 s and the robot falls, as the paper's k = 2 does: the
  # capture point leaves at 1.09 s, the pelvis sinks 9 cm by 2.2 s, and at 2.35-2.37 s, on the
  # way down, a thigh touches the floor or the torques pass 3.7e5 N m and mujoco diverges
  # (fall_reason; which, and the ms, round-off decides: docs/speed.md), the time counted.
  # what the working controller still achieves: |q| stays under 0.5 until 2.188 s; crippled it
  # leaves 0.5 at 2.043 s (q_weight 0) and 0.773 s (w_u 0): the limit halfway
  q_within: {limit: 0.5, until: 2.11}
  fall_time_min: 2.0      # s
  upright: false          # falls (paper: falls)
  capture_inside: false   # the capture point leaves the support polygon at 1.09 s
render: {snapshot_every: 0.2, width: 640, height: 480, video: true}
