# slot_test_006: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000006: agent_radius=0.130 shape=stick aspect=4 object=0.557x0.139 walls=3 clearance=0.013 gap=0.286 slot=0.199 wall_thickness=0.257
name: slot_test_006
bounds: [-3.881, -0.970, 3.881, 0.970]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.228, -0.437]
object:
  shape: {box: [0.557, 0.139, 0.200]}
  start: [-2.663, -0.221]
goal: {center: [2.664, -0.455], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.257, 0.949, 0.4]}, pose: [-1.942, -0.496]}
  - {shape: {box: [0.257, 0.263, 0.4]}, pose: [-1.942, 0.309]}
  - {shape: {box: [0.257, 0.928, 0.4]}, pose: [-0.125, -0.506]}
  - {shape: {box: [0.257, 0.283, 0.4]}, pose: [-0.125, 0.299]}
  - {shape: {box: [0.257, 0.788, 0.4]}, pose: [1.932, -0.576]}
  - {shape: {box: [0.257, 0.423, 0.4]}, pose: [1.932, 0.229]}
  - {shape: {box: [1.194, 0.100, 0.4]}, pose: [-3.284, 0.390]}
  - {shape: {box: [0.330, 0.100, 0.4]}, pose: [-2.236, 0.390]}
  - {shape: {box: [0.265, 0.100, 0.4]}, pose: [-1.681, 0.390]}
  - {shape: {box: [1.009, 0.100, 0.4]}, pose: [-0.758, 0.390]}
  - {shape: {box: [1.093, 0.100, 0.4]}, pose: [0.550, 0.390]}
  - {shape: {box: [0.421, 0.100, 0.4]}, pose: [1.593, 0.390]}
  - {shape: {box: [1.436, 0.100, 0.4]}, pose: [2.778, 0.390]}
  - {shape: {box: [0.098, 0.100, 0.4]}, pose: [3.831, 0.390]}
