# sofa_test_051: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000052: agent_radius=0.190 box=0.809x0.289 doorway=0.420 wall=0.197 yaw=1.463 rooms=1.754+1.709x1.754
# feasible by reference: reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2023203 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.773 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.802 m) puts it wholly past the wall
# reference: a way with grasp end-, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2023203 nodes expanded)
name: sofa_test_051
bounds: [-2.056, -1.027, 1.904, 1.027]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.971, -0.541]
object: {name: bar, shape: {box: [0.809, 0.289, 0.100]}, start: [0.877, 0.243, 1.463], mass: 0.3}
goal: {center: [-0.952, -0.269], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.860, 0.100, 0.300]}, pose: [-0.076, 0.927]}
  - {shape: {box: [3.860, 0.100, 0.300]}, pose: [-0.076, -0.927]}
  - {shape: {box: [0.100, 1.754, 0.300]}, pose: [1.804, -0.000]}
  - {shape: {box: [0.100, 1.754, 0.300]}, pose: [-1.956, -0.000]}
  - {shape: {box: [0.197, 0.936, 0.300]}, pose: [-0.099, 0.409]}
  - {shape: {box: [0.197, 0.398, 0.300]}, pose: [-0.099, -0.678]}
