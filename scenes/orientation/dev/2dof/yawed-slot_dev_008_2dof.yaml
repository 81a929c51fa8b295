# yawed-slot_dev_008: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.538 rad is 1.431 rad from the start yaw -0.107 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 14: agent_radius=0.170 shape=stick aspect=3 object=0.495x0.165 walls=4 clearance=0.013 gap=0.366 slot=0.225 wall_thickness=0.195 yaw=-0.107 goal_yaw=-1.538 yaw_tolerance=0.200
name: yawed-slot_dev_008_2dof
bounds: [-4.725, -1.090, 4.725, 1.090]
robot: robots/disc_agent_r170.urdf
agent_start: [-4.173, 0.092]
object:
  shape: {box: [0.495, 0.165, 0.200]}
  start: [-3.390, -0.941, -0.107]
goal: {center: [3.829, 0.055], size: [0.300, 0.300], yaw: -1.538, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.195, 1.105, 0.4]}, pose: [-2.897, -0.537]}
  - {shape: {box: [0.195, 0.270, 0.4]}, pose: [-2.897, 0.375]}
  - {shape: {box: [0.195, 0.599, 0.4]}, pose: [-1.072, -0.790]}
  - {shape: {box: [0.195, 0.776, 0.4]}, pose: [-1.072, 0.122]}
  - {shape: {box: [0.195, 0.861, 0.4]}, pose: [0.662, -0.659]}
  - {shape: {box: [0.195, 0.514, 0.4]}, pose: [0.662, 0.253]}
  - {shape: {box: [0.195, 0.807, 0.4]}, pose: [2.688, -0.686]}
  - {shape: {box: [0.195, 0.568, 0.4]}, pose: [2.688, 0.226]}
  - {shape: {box: [0.178, 0.100, 0.4]}, pose: [-4.636, 0.460]}
  - {shape: {box: [1.186, 0.100, 0.4]}, pose: [-3.588, 0.460]}
  - {shape: {box: [0.066, 0.100, 0.4]}, pose: [-2.767, 0.460]}
  - {shape: {box: [1.198, 0.100, 0.4]}, pose: [-1.769, 0.460]}
  - {shape: {box: [0.284, 0.100, 0.4]}, pose: [-0.833, 0.460]}
  - {shape: {box: [0.890, 0.100, 0.4]}, pose: [0.120, 0.460]}
  - {shape: {box: [0.257, 0.100, 0.4]}, pose: [0.889, 0.460]}
  - {shape: {box: [1.207, 0.100, 0.4]}, pose: [1.986, 0.460]}
  - {shape: {box: [0.830, 0.100, 0.4]}, pose: [3.200, 0.460]}
  - {shape: {box: [0.744, 0.100, 0.4]}, pose: [4.353, 0.460]}
