# slot_test2_028: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000028: agent_radius=0.210 shape=stick aspect=2 object=0.611x0.306 walls=3 clearance=0.048 gap=0.516 slot=0.366 wall_thickness=0.311
name: slot_test2_028
bounds: [-4.337, -1.255, 4.337, 1.255]
robot: robots/disc_agent_r210.urdf
agent_start: [-4.053, 0.072]
object:
  shape: {box: [0.611, 0.306, 0.200]}
  start: [-2.822, -0.862]
goal: {center: [2.779, 0.137], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.311, 0.886, 0.4]}, pose: [-2.251, -0.812]}
  - {shape: {box: [0.311, 0.528, 0.4]}, pose: [-2.251, 0.261]}
  - {shape: {box: [0.311, 0.497, 0.4]}, pose: [0.130, -1.006]}
  - {shape: {box: [0.311, 0.917, 0.4]}, pose: [0.130, 0.067]}
  - {shape: {box: [0.311, 0.579, 0.4]}, pose: [2.211, -0.965]}
  - {shape: {box: [0.311, 0.835, 0.4]}, pose: [2.211, 0.108]}
  - {shape: {box: [0.467, 0.100, 0.4]}, pose: [-4.103, 0.475]}
  - {shape: {box: [0.947, 0.100, 0.4]}, pose: [-2.880, 0.475]}
  - {shape: {box: [1.007, 0.100, 0.4]}, pose: [-1.592, 0.475]}
  - {shape: {box: [0.547, 0.100, 0.4]}, pose: [-0.299, 0.475]}
  - {shape: {box: [0.361, 0.100, 0.4]}, pose: [0.466, 0.475]}
  - {shape: {box: [0.893, 0.100, 0.4]}, pose: [1.609, 0.475]}
  - {shape: {box: [0.519, 0.100, 0.4]}, pose: [2.626, 0.475]}
  - {shape: {box: [0.935, 0.100, 0.4]}, pose: [3.869, 0.475]}
