# slot_dev_001: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 1: agent_radius=0.230 shape=stick aspect=2 object=0.589x0.295 walls=1 clearance=0.020 gap=0.500 slot=0.355 wall_thickness=0.289
name: slot_dev_001
bounds: [-2.229, -1.420, 2.229, 1.420]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.874, -0.762]
object:
  shape: {box: [0.589, 0.295, 0.200]}
  start: [-0.738, 0.147]
goal: {center: [0.819, -0.727], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.289, 1.087, 0.4]}, pose: [-0.165, -0.877]}
  - {shape: {box: [0.289, 0.568, 0.4]}, pose: [-0.165, 0.306]}
  - {shape: {box: [1.116, 0.100, 0.4]}, pose: [-1.671, 0.540]}
  - {shape: {box: [0.304, 0.100, 0.4]}, pose: [-0.461, 0.540]}
  - {shape: {box: [0.822, 0.100, 0.4]}, pose: [0.391, 0.540]}
  - {shape: {box: [0.928, 0.100, 0.4]}, pose: [1.766, 0.540]}
