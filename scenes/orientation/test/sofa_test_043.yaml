# sofa_test_043: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000044: agent_radius=0.210 box=0.732x0.331 doorway=0.460 wall=0.190 yaw=1.363 rooms=1.806+1.632x1.806
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 2230533 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.699 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.756 m) puts it wholly past the wall
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 2230533 nodes expanded)
name: sofa_test_043
bounds: [-1.972, -1.053, 1.956, 1.053]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.447, -0.202]
object: {name: bar, shape: {box: [0.732, 0.331, 0.100]}, start: [0.903, 0.307, -1.363], mass: 0.3}
goal: {center: [-0.906, 0.486], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.828, 0.100, 0.300]}, pose: [-0.008, -0.953]}
  - {shape: {box: [3.828, 0.100, 0.300]}, pose: [-0.008, 0.953]}
  - {shape: {box: [0.100, 1.806, 0.300]}, pose: [1.856, 0.000]}
  - {shape: {box: [0.100, 1.806, 0.300]}, pose: [-1.872, 0.000]}
  - {shape: {box: [0.190, 1.159, 0.300]}, pose: [-0.095, -0.324]}
  - {shape: {box: [0.190, 0.187, 0.300]}, pose: [-0.095, 0.810]}
