# slot_dev_014: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 14: agent_radius=0.170 shape=stick aspect=3 object=0.495x0.165 walls=3 clearance=0.013 gap=0.366 slot=0.225 wall_thickness=0.195
name: slot_dev_014
bounds: [-3.763, -1.060, 3.763, 1.060]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.879, -0.054]
object:
  shape: {box: [0.495, 0.165, 0.200]}
  start: [-3.020, -0.364]
goal: {center: [3.300, -0.848], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.195, 0.938, 0.4]}, pose: [-2.035, -0.591]}
  - {shape: {box: [0.195, 0.268, 0.4]}, pose: [-2.035, 0.236]}
  - {shape: {box: [0.195, 0.521, 0.4]}, pose: [-0.300, -0.799]}
  - {shape: {box: [0.195, 0.684, 0.4]}, pose: [-0.300, 0.028]}
  - {shape: {box: [0.195, 0.736, 0.4]}, pose: [1.725, -0.692]}
  - {shape: {box: [0.195, 0.469, 0.4]}, pose: [1.725, 0.136]}
  - {shape: {box: [0.839, 0.100, 0.4]}, pose: [-3.343, 0.320]}
  - {shape: {box: [0.425, 0.100, 0.4]}, pose: [-2.345, 0.320]}
  - {shape: {box: [0.159, 0.100, 0.4]}, pose: [-1.858, 0.320]}
  - {shape: {box: [1.015, 0.100, 0.4]}, pose: [-0.905, 0.320]}
  - {shape: {box: [0.069, 0.100, 0.4]}, pose: [-0.168, 0.320]}
  - {shape: {box: [1.395, 0.100, 0.4]}, pose: [0.930, 0.320]}
  - {shape: {box: [0.371, 0.100, 0.4]}, pose: [2.008, 0.320]}
  - {shape: {box: [1.203, 0.100, 0.4]}, pose: [3.161, 0.320]}
