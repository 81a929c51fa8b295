# yawed-slot_test2_012: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.437 rad is 0.905 rad from the start yaw -0.532 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000025: agent_radius=0.100 shape=stick aspect=5 object=0.400x0.080 walls=2 clearance=0.049 gap=0.298 slot=0.140 wall_thickness=0.100 yaw=-0.532 goal_yaw=-1.437 yaw_tolerance=0.200
name: yawed-slot_test2_012_2dof
bounds: [-1.960, -0.990, 1.960, 0.990]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.960, -0.214]
object:
  shape: {box: [0.400, 0.080, 0.200]}
  start: [-1.317, -0.165, -0.532]
goal: {center: [1.364, -0.525], size: [0.300, 0.300], yaw: -1.437, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.100, 0.811, 0.4]}, pose: [-0.650, -0.585]}
  - {shape: {box: [0.100, 0.389, 0.4]}, pose: [-0.650, 0.156]}
  - {shape: {box: [0.100, 0.464, 0.4]}, pose: [0.650, -0.758]}
  - {shape: {box: [0.100, 0.736, 0.4]}, pose: [0.650, -0.018]}
  - {shape: {box: [0.380, 0.100, 0.4]}, pose: [-1.770, 0.300]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [-0.991, 0.300]}
  - {shape: {box: [0.842, 0.100, 0.4]}, pose: [-0.179, 0.300]}
  - {shape: {box: [0.060, 0.100, 0.4]}, pose: [0.570, 0.300]}
  - {shape: {box: [0.218, 0.100, 0.4]}, pose: [0.809, 0.300]}
  - {shape: {box: [0.744, 0.100, 0.4]}, pose: [1.588, 0.300]}
