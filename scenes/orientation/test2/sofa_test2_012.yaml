# sofa_test2_012: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000012: agent_radius=0.120 box=0.688x0.254 doorway=0.350 wall=0.148 yaw=1.441 rooms=1.516+1.588x1.516
# feasible by reference: reference: a way with grasp end+, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1715530 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.657 m along y, more than the 0.350 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.692 m) puts it wholly past the wall
# reference: a way with grasp end+, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1715530 nodes expanded)
name: sofa_test2_012
bounds: [-1.886, -0.908, 1.666, 0.908]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [1.106, 0.432]
object: {name: bar, shape: {box: [0.688, 0.254, 0.100]}, start: [0.758, -0.316, 1.441], mass: 0.3}
goal: {center: [-0.842, -0.272], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.452, 0.100, 0.300]}, pose: [-0.110, 0.808]}
  - {shape: {box: [3.452, 0.100, 0.300]}, pose: [-0.110, -0.808]}
  - {shape: {box: [0.100, 1.516, 0.300]}, pose: [1.566, -0.000]}
  - {shape: {box: [0.100, 1.516, 0.300]}, pose: [-1.786, -0.000]}
  - {shape: {box: [0.148, 0.855, 0.300]}, pose: [-0.074, 0.331]}
  - {shape: {box: [0.148, 0.311, 0.300]}, pose: [-0.074, -0.603]}
