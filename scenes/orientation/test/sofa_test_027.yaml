# sofa_test_027: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000028: agent_radius=0.120 box=0.624x0.223 doorway=0.285 wall=0.232 yaw=1.293 rooms=1.428+1.524x1.428
# feasible by reference: reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 1582030 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.596 m along y, more than the 0.285 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.744 m) puts it wholly past the wall
# reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 1582030 nodes expanded)
name: sofa_test_027
bounds: [-1.578, -0.864, 1.906, 0.864]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.223, -0.353]
object: {name: bar, shape: {box: [0.624, 0.223, 0.100]}, start: [-0.714, 0.141, 1.293], mass: 0.3}
goal: {center: [0.894, 0.134], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.384, 0.100, 0.300]}, pose: [0.164, -0.764]}
  - {shape: {box: [3.384, 0.100, 0.300]}, pose: [0.164, 0.764]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [-1.478, 0.000]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [1.806, 0.000]}
  - {shape: {box: [0.232, 0.706, 0.300]}, pose: [0.116, -0.361]}
  - {shape: {box: [0.232, 0.438, 0.300]}, pose: [0.116, 0.495]}
