# yawed-slot_test2_011: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.054 rad is 1.117 rad from the start yaw -0.063 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000024: agent_radius=0.240 shape=stick aspect=4 object=0.855x0.214 walls=3 clearance=0.044 gap=0.568 slot=0.274 wall_thickness=0.555 yaw=-0.063 goal_yaw=1.054 yaw_tolerance=0.200
name: yawed-slot_test2_011_2dof
bounds: [-5.447, -1.445, 5.447, 1.445]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.329, 0.123]
object:
  shape: {box: [0.855, 0.214, 0.200]}
  start: [-4.107, -0.781, -0.063]
goal: {center: [3.845, -0.450], size: [0.300, 0.300], yaw: 1.054, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.555, 0.651, 0.4]}, pose: [-2.960, -1.119]}
  - {shape: {box: [0.555, 1.115, 0.4]}, pose: [-2.960, 0.037]}
  - {shape: {box: [0.555, 0.467, 0.4]}, pose: [-0.055, -1.212]}
  - {shape: {box: [0.555, 1.299, 0.4]}, pose: [-0.055, -0.054]}
  - {shape: {box: [0.555, 0.709, 0.4]}, pose: [2.810, -1.091]}
  - {shape: {box: [0.555, 1.057, 0.4]}, pose: [2.810, 0.067]}
  - {shape: {box: [0.521, 0.100, 0.4]}, pose: [-5.187, 0.545]}
  - {shape: {box: [1.121, 0.100, 0.4]}, pose: [-3.798, 0.545]}
  - {shape: {box: [0.172, 0.100, 0.4]}, pose: [-2.596, 0.545]}
  - {shape: {box: [1.610, 0.100, 0.4]}, pose: [-1.137, 0.545]}
  - {shape: {box: [0.627, 0.100, 0.4]}, pose: [0.536, 0.545]}
  - {shape: {box: [1.115, 0.100, 0.4]}, pose: [1.975, 0.545]}
  - {shape: {box: [1.340, 0.100, 0.4]}, pose: [3.758, 0.545]}
  - {shape: {box: [0.452, 0.100, 0.4]}, pose: [5.222, 0.545]}
