# sofa_test2_045: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000046: agent_radius=0.130 box=0.750x0.255 doorway=0.311 wall=0.213 yaw=1.276 rooms=1.574+1.650x1.574
# feasible by reference: reference: a way with grasp end+, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1728968 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.716 m along y, more than the 0.311 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.788 m) puts it wholly past the wall
# reference: a way with grasp end+, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 1728968 nodes expanded)
name: sofa_test2_045
bounds: [-2.013, -0.937, 1.724, 0.937]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [0.183, -0.022]
object: {name: bar, shape: {box: [0.750, 0.255, 0.100]}, start: [0.787, 0.088, 1.276], mass: 0.3}
goal: {center: [-0.938, 0.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.637, 0.100, 0.300]}, pose: [-0.144, 0.837]}
  - {shape: {box: [3.637, 0.100, 0.300]}, pose: [-0.144, -0.837]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [1.624, -0.000]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [-1.913, -0.000]}
  - {shape: {box: [0.213, 0.557, 0.300]}, pose: [-0.107, 0.509]}
  - {shape: {box: [0.213, 0.707, 0.300]}, pose: [-0.107, -0.434]}
