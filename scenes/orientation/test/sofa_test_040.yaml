# sofa_test_040: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000041: agent_radius=0.200 box=0.540x0.169 doorway=0.440 wall=0.189 yaw=1.584 rooms=1.414+1.440x1.414
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1460409 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.659 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1460409 nodes expanded)
name: sofa_test_040
bounds: [-1.564, -0.857, 1.779, 0.857]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.062, 0.342]
object: {name: bar, shape: {box: [0.540, 0.169, 0.100]}, start: [-0.707, -0.077, 1.584], mass: 0.3}
goal: {center: [0.809, -0.209], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.243, 0.100, 0.300]}, pose: [0.108, -0.757]}
  - {shape: {box: [3.243, 0.100, 0.300]}, pose: [0.108, 0.757]}
  - {shape: {box: [0.100, 1.414, 0.300]}, pose: [-1.464, 0.000]}
  - {shape: {box: [0.100, 1.414, 0.300]}, pose: [1.679, 0.000]}
  - {shape: {box: [0.189, 0.278, 0.300]}, pose: [0.095, -0.568]}
  - {shape: {box: [0.189, 0.696, 0.300]}, pose: [0.095, 0.359]}
