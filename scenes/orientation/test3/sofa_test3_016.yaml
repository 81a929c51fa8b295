# sofa_test3_016: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000017: agent_radius=0.150 box=0.625x0.237 doorway=0.340 wall=0.142 yaw=1.450 rooms=1.494+1.525x1.494
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1672405 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.597 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.655 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1672405 nodes expanded)
name: sofa_test3_016
bounds: [-1.817, -0.897, 1.644, 0.897]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [0.334, 0.245]
object: {name: bar, shape: {box: [0.625, 0.237, 0.100]}, start: [0.747, -0.340, 1.450], mass: 0.3}
goal: {center: [-0.805, -0.236], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.361, 0.100, 0.300]}, pose: [-0.086, 0.797]}
  - {shape: {box: [3.361, 0.100, 0.300]}, pose: [-0.086, -0.797]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [1.544, -0.000]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [-1.717, -0.000]}
  - {shape: {box: [0.142, 0.813, 0.300]}, pose: [-0.071, 0.341]}
  - {shape: {box: [0.142, 0.341, 0.300]}, pose: [-0.071, -0.577]}
