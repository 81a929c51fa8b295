# sofa_test3_055: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000056: agent_radius=0.130 box=0.417x0.219 doorway=0.317 wall=0.241 yaw=1.563 rooms=1.314+1.317x1.314
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1524156 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.398 m along y, more than the 0.317 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.649 m) puts it wholly past the wall
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 1524156 nodes expanded)
name: sofa_test3_055
bounds: [-1.464, -0.807, 1.708, 0.807]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-0.390, -0.292]
object: {name: bar, shape: {box: [0.417, 0.219, 0.100]}, start: [-0.657, 0.194, -1.563], mass: 0.3}
goal: {center: [0.800, -0.345], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.072, 0.100, 0.300]}, pose: [0.122, 0.707]}
  - {shape: {box: [3.072, 0.100, 0.300]}, pose: [0.122, -0.707]}
  - {shape: {box: [0.100, 1.314, 0.300]}, pose: [-1.364, -0.000]}
  - {shape: {box: [0.100, 1.314, 0.300]}, pose: [1.608, -0.000]}
  - {shape: {box: [0.241, 0.844, 0.300]}, pose: [0.121, 0.235]}
  - {shape: {box: [0.241, 0.154, 0.300]}, pose: [0.121, -0.580]}
