# yawed-slot_test2_009: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.859 rad is 2.753 rad from the start yaw -1.671 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000022: agent_radius=0.220 shape=stick aspect=3 object=0.720x0.240 walls=2 clearance=0.027 gap=0.494 slot=0.300 wall_thickness=0.420 yaw=-1.671 goal_yaw=1.859 yaw_tolerance=0.200
name: yawed-slot_test2_009_2dof
bounds: [-3.400, -1.270, 3.400, 1.270]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.260, 0.009]
object:
  shape: {box: [0.720, 0.240, 0.200]}
  start: [-2.048, -0.599, -1.671]
goal: {center: [2.586, -0.344], size: [0.300, 0.300], yaw: 1.859, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.420, 0.582, 0.4]}, pose: [-1.280, -0.979]}
  - {shape: {box: [0.420, 0.908, 0.4]}, pose: [-1.280, 0.066]}
  - {shape: {box: [0.420, 0.737, 0.4]}, pose: [1.130, -0.901]}
  - {shape: {box: [0.420, 0.753, 0.4]}, pose: [1.130, 0.143]}
  - {shape: {box: [0.896, 0.100, 0.4]}, pose: [-2.952, 0.470]}
  - {shape: {box: [0.520, 0.100, 0.4]}, pose: [-1.750, 0.470]}
  - {shape: {box: [0.784, 0.100, 0.4]}, pose: [-0.678, 0.470]}
  - {shape: {box: [0.712, 0.100, 0.4]}, pose: [0.564, 0.470]}
  - {shape: {box: [0.381, 0.100, 0.4]}, pose: [1.530, 0.470]}
  - {shape: {box: [1.185, 0.100, 0.4]}, pose: [2.808, 0.470]}
