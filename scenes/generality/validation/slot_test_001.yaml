# slot_test_001: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000001: agent_radius=0.250 shape=stick aspect=5 object=0.988x0.198 walls=4 clearance=0.016 gap=0.532 slot=0.258 wall_thickness=0.688
name: slot_test_001
bounds: [-7.726, -1.445, 7.726, 1.445]
robot: robots/disc_agent_r250.urdf
agent_start: [-7.043, -0.672]
object:
  shape: {box: [0.988, 0.198, 0.200]}
  start: [-5.878, -0.279]
goal: {center: [6.741, -0.277], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.688, 0.922, 0.4]}, pose: [-4.692, -0.984]}
  - {shape: {box: [0.688, 0.740, 0.4]}, pose: [-4.692, 0.105]}
  - {shape: {box: [0.688, 0.600, 0.4]}, pose: [-1.654, -1.145]}
  - {shape: {box: [0.688, 1.062, 0.4]}, pose: [-1.654, -0.056]}
  - {shape: {box: [0.688, 1.158, 0.4]}, pose: [1.474, -0.866]}
  - {shape: {box: [0.688, 0.504, 0.4]}, pose: [1.474, 0.223]}
  - {shape: {box: [0.688, 1.135, 0.4]}, pose: [4.762, -0.878]}
  - {shape: {box: [0.688, 0.527, 0.4]}, pose: [4.762, 0.212]}
  - {shape: {box: [0.199, 0.100, 0.4]}, pose: [-7.627, 0.425]}
  - {shape: {box: [1.959, 0.100, 0.4]}, pose: [-6.016, 0.425]}
  - {shape: {box: [0.257, 0.100, 0.4]}, pose: [-4.220, 0.425]}
  - {shape: {box: [1.561, 0.100, 0.4]}, pose: [-2.779, 0.425]}
  - {shape: {box: [1.193, 0.100, 0.4]}, pose: [-0.714, 0.425]}
  - {shape: {box: [0.715, 0.100, 0.4]}, pose: [0.772, 0.425]}
  - {shape: {box: [1.287, 0.100, 0.4]}, pose: [2.461, 0.425]}
  - {shape: {box: [0.781, 0.100, 0.4]}, pose: [4.027, 0.425]}
  - {shape: {box: [0.485, 0.100, 0.4]}, pose: [5.348, 0.425]}
  - {shape: {box: [1.603, 0.100, 0.4]}, pose: [6.925, 0.425]}
