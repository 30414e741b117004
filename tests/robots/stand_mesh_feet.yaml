# the mesh-footed test robot (a hexagonal mesh per foot: soles of 6 points) stands 2 s on
# its k = 2 controller (issue 17: a robot whose feet are not boxes)
name: stand_mesh_feet
robot: mesh_feet.xml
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
  # rad: flat; measured 1.8 mrad (mujoco's mesh-plane collision gives 3 contacts of the
  # hexagon's 6 corners, and the soft sole settles a little tilted)
  foot_tilt_max: 0.005
render: {snapshot_every: 1.0, width: 320, height: 240, video: false}
