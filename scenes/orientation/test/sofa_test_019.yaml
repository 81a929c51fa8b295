# sofa_test_019: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000019: agent_radius=0.240 box=0.620x0.283 doorway=0.520 wall=0.271 yaw=1.460 rooms=1.716+1.520x1.716
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1965533 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.781 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1965533 nodes expanded)
name: sofa_test_019
bounds: [-1.941, -1.008, 1.866, 1.008]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.324, 0.542]
object: {name: bar, shape: {box: [0.620, 0.283, 0.100]}, start: [0.858, 0.075, -1.460], mass: 0.3}
goal: {center: [-0.931, -0.413], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.707, 0.100, 0.300]}, pose: [-0.037, -0.908]}
  - {shape: {box: [3.707, 0.100, 0.300]}, pose: [-0.037, 0.908]}
  - {shape: {box: [0.100, 1.716, 0.300]}, pose: [1.766, 0.000]}
  - {shape: {box: [0.100, 1.716, 0.300]}, pose: [-1.841, 0.000]}
  - {shape: {box: [0.271, 0.185, 0.300]}, pose: [-0.136, -0.766]}
  - {shape: {box: [0.271, 1.011, 0.300]}, pose: [-0.136, 0.353]}
