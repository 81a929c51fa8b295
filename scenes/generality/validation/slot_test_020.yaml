# slot_test_020: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000020: agent_radius=0.200 shape=stick aspect=4 object=1.047x0.262 walls=2 clearance=0.011 gap=0.422 slot=0.322 wall_thickness=0.747
name: slot_test_020
bounds: [-4.122, -1.410, 4.122, 1.410]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.025, -0.611]
object:
  shape: {box: [1.047, 0.262, 0.200]}
  start: [-2.676, 0.168]
goal: {center: [2.680, -0.533], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.747, 0.585, 0.4]}, pose: [-1.528, -1.117]}
  - {shape: {box: [0.747, 1.203, 0.4]}, pose: [-1.528, 0.099]}
  - {shape: {box: [0.747, 0.542, 0.4]}, pose: [1.538, -1.139]}
  - {shape: {box: [0.747, 1.246, 0.4]}, pose: [1.538, 0.077]}
  - {shape: {box: [0.381, 0.100, 0.4]}, pose: [-3.931, 0.650]}
  - {shape: {box: [1.417, 0.100, 0.4]}, pose: [-2.611, 0.650]}
  - {shape: {box: [1.625, 0.100, 0.4]}, pose: [-0.343, 0.650]}
  - {shape: {box: [0.273, 0.100, 0.4]}, pose: [1.028, 0.650]}
  - {shape: {box: [1.470, 0.100, 0.4]}, pose: [2.647, 0.650]}
  - {shape: {box: [0.318, 0.100, 0.4]}, pose: [3.963, 0.650]}
