# slot_test_017: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000017: agent_radius=0.160 shape=stick aspect=4 object=0.498x0.125 walls=1 clearance=0.039 gap=0.398 slot=0.185 wall_thickness=0.198
name: slot_test_017
bounds: [-1.634, -1.090, 1.634, 1.090]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.034, -0.515]
object:
  shape: {box: [0.498, 0.125, 0.200]}
  start: [-0.678, -0.067]
goal: {center: [1.263, 0.143], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.198, 0.867, 0.4]}, pose: [-0.055, -0.656]}
  - {shape: {box: [0.198, 0.578, 0.4]}, pose: [-0.055, 0.251]}
  - {shape: {box: [0.390, 0.100, 0.4]}, pose: [-1.439, 0.490]}
  - {shape: {box: [0.692, 0.100, 0.4]}, pose: [-0.500, 0.490]}
  - {shape: {box: [1.041, 0.100, 0.4]}, pose: [0.565, 0.490]}
  - {shape: {box: [0.151, 0.100, 0.4]}, pose: [1.558, 0.490]}
