# slot_test2_038: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000038: agent_radius=0.180 shape=stick aspect=4 object=0.848x0.212 walls=3 clearance=0.038 gap=0.436 slot=0.272 wall_thickness=0.548
name: slot_test2_038
bounds: [-5.092, -1.325, 5.092, 1.325]
robot: robots/disc_agent_r180.urdf
agent_start: [-4.233, -0.099]
object:
  shape: {box: [0.848, 0.212, 0.200]}
  start: [-3.827, -0.633]
goal: {center: [4.129, -0.643], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.548, 1.319, 0.4]}, pose: [-2.758, -0.666]}
  - {shape: {box: [0.548, 0.309, 0.4]}, pose: [-2.758, 0.421]}
  - {shape: {box: [0.548, 1.338, 0.4]}, pose: [0.140, -0.656]}
  - {shape: {box: [0.548, 0.290, 0.4]}, pose: [0.140, 0.430]}
  - {shape: {box: [0.548, 1.110, 0.4]}, pose: [2.758, -0.770]}
  - {shape: {box: [0.548, 0.518, 0.4]}, pose: [2.758, 0.316]}
  - {shape: {box: [0.765, 0.100, 0.4]}, pose: [-4.710, 0.525]}
  - {shape: {box: [0.859, 0.100, 0.4]}, pose: [-3.462, 0.525]}
  - {shape: {box: [0.476, 0.100, 0.4]}, pose: [-2.246, 0.525]}
  - {shape: {box: [1.438, 0.100, 0.4]}, pose: [-0.853, 0.525]}
  - {shape: {box: [0.353, 0.100, 0.4]}, pose: [0.590, 0.525]}
  - {shape: {box: [1.281, 0.100, 0.4]}, pose: [1.843, 0.525]}
  - {shape: {box: [1.387, 0.100, 0.4]}, pose: [3.725, 0.525]}
  - {shape: {box: [0.237, 0.100, 0.4]}, pose: [4.973, 0.525]}
