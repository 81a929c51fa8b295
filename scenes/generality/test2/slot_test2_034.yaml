# slot_test2_034: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000034: agent_radius=0.250 shape=stick aspect=3 object=0.761x0.254 walls=1 clearance=0.025 gap=0.550 slot=0.314 wall_thickness=0.461
name: slot_test2_034
bounds: [-2.726, -1.475, 2.726, 1.475]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.332, -0.624]
object:
  shape: {box: [0.761, 0.254, 0.200]}
  start: [-1.281, -0.037]
goal: {center: [0.779, -0.354], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.461, 1.323, 0.4]}, pose: [-0.005, -0.814]}
  - {shape: {box: [0.461, 0.363, 0.4]}, pose: [-0.005, 0.343]}
  - {shape: {box: [1.156, 0.100, 0.4]}, pose: [-2.148, 0.475]}
  - {shape: {box: [0.784, 0.100, 0.4]}, pose: [-0.628, 0.475]}
  - {shape: {box: [1.546, 0.100, 0.4]}, pose: [0.998, 0.475]}
  - {shape: {box: [0.404, 0.100, 0.4]}, pose: [2.524, 0.475]}
