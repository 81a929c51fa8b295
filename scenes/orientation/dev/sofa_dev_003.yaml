# sofa_dev_003: orientation dev problem of `regrasp scenes --family sofa --set dev`.
# sofa seed 4: agent_radius=0.200 box=0.699x0.269 doorway=0.440 wall=0.247 yaw=1.593 rooms=1.670+1.599x1.670
# feasible by reference: reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1926200 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.668 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.796 m) puts it wholly past the wall
# reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1926200 nodes expanded)
name: sofa_dev_003
bounds: [-1.820, -0.985, 1.996, 0.985]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.410, 0.075]
object: {name: bar, shape: {box: [0.699, 0.269, 0.100]}, start: [-0.835, -0.398, -1.593], mass: 0.3}
goal: {center: [0.947, -0.381], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.716, 0.100, 0.300]}, pose: [0.088, 0.885]}
  - {shape: {box: [3.716, 0.100, 0.300]}, pose: [0.088, -0.885]}
  - {shape: {box: [0.100, 1.670, 0.300]}, pose: [-1.720, -0.000]}
  - {shape: {box: [0.100, 1.670, 0.300]}, pose: [1.896, -0.000]}
  - {shape: {box: [0.247, 0.996, 0.300]}, pose: [0.124, 0.337]}
  - {shape: {box: [0.247, 0.234, 0.300]}, pose: [0.124, -0.718]}
