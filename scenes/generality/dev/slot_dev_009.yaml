# slot_dev_009: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 9: agent_radius=0.170 shape=stick aspect=5 object=1.129x0.226 walls=2 clearance=0.031 gap=0.402 slot=0.286 wall_thickness=0.829
name: slot_dev_009
bounds: [-4.464, -1.155, 4.464, 1.155]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.775, -0.540]
object:
  shape: {box: [1.129, 0.226, 0.200]}
  start: [-3.481, -0.888]
goal: {center: [3.475, -0.172], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.829, 0.673, 0.4]}, pose: [-1.689, -0.819]}
  - {shape: {box: [0.829, 0.691, 0.4]}, pose: [-1.689, 0.149]}
  - {shape: {box: [0.829, 0.409, 0.4]}, pose: [1.740, -0.951]}
  - {shape: {box: [0.829, 0.955, 0.4]}, pose: [1.740, 0.018]}
  - {shape: {box: [1.485, 0.100, 0.4]}, pose: [-3.721, 0.445]}
  - {shape: {box: [0.473, 0.100, 0.4]}, pose: [-2.340, 0.445]}
  - {shape: {box: [1.199, 0.100, 0.4]}, pose: [-0.675, 0.445]}
  - {shape: {box: [0.999, 0.100, 0.4]}, pose: [0.826, 0.445]}
  - {shape: {box: [0.174, 0.100, 0.4]}, pose: [2.241, 0.445]}
  - {shape: {box: [1.734, 0.100, 0.4]}, pose: [3.597, 0.445]}
