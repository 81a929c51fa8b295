# sofa_test_061: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000062: agent_radius=0.190 box=0.655x0.312 doorway=0.420 wall=0.130 yaw=1.829 rooms=1.698+1.555x1.698
# feasible by reference: reference: a way with grasp end-, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 2085914 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.626 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.657 m) puts it wholly past the wall
# reference: a way with grasp end-, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 2085914 nodes expanded)
name: sofa_test_061
bounds: [-1.848, -0.999, 1.835, 0.999]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.418, -0.587]
object: {name: bar, shape: {box: [0.655, 0.312, 0.100]}, start: [-0.849, -0.318, -1.829], mass: 0.3}
goal: {center: [0.808, 0.196], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.583, 0.100, 0.300]}, pose: [-0.006, 0.899]}
  - {shape: {box: [3.583, 0.100, 0.300]}, pose: [-0.006, -0.899]}
  - {shape: {box: [0.100, 1.698, 0.300]}, pose: [-1.748, -0.000]}
  - {shape: {box: [0.100, 1.698, 0.300]}, pose: [1.735, -0.000]}
  - {shape: {box: [0.130, 0.443, 0.300]}, pose: [0.065, 0.628]}
  - {shape: {box: [0.130, 0.835, 0.300]}, pose: [0.065, -0.432]}
