# sofa_test_058: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000059: agent_radius=0.150 box=0.597x0.243 doorway=0.340 wall=0.296 yaw=1.847 rooms=1.488+1.497x1.488
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1725010 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.570 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.794 m) puts it wholly past the wall
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1725010 nodes expanded)
name: sofa_test_058
bounds: [-1.943, -0.894, 1.638, 0.894]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [1.213, 0.163]
object: {name: bar, shape: {box: [0.597, 0.243, 0.100]}, start: [0.744, -0.221, 1.847], mass: 0.3}
goal: {center: [-0.945, -0.169], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.481, 0.100, 0.300]}, pose: [-0.153, 0.794]}
  - {shape: {box: [3.481, 0.100, 0.300]}, pose: [-0.153, -0.794]}
  - {shape: {box: [0.100, 1.488, 0.300]}, pose: [1.538, -0.000]}
  - {shape: {box: [0.100, 1.488, 0.300]}, pose: [-1.843, -0.000]}
  - {shape: {box: [0.296, 0.743, 0.300]}, pose: [-0.148, 0.373]}
  - {shape: {box: [0.296, 0.405, 0.300]}, pose: [-0.148, -0.542]}
