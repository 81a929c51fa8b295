# sofa_test2_013: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000013: agent_radius=0.110 box=0.744x0.288 doorway=0.380 wall=0.280 yaw=1.567 rooms=1.590+1.644x1.590
# feasible by reference: reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1809830 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.711 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.852 m) puts it wholly past the wall
# reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1809830 nodes expanded)
name: sofa_test2_013
bounds: [-2.074, -0.945, 1.740, 0.945]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.396, -0.470]
object: {name: bar, shape: {box: [0.744, 0.288, 0.100]}, start: [0.795, 0.104, -1.567], mass: 0.3}
goal: {center: [-1.002, -0.275], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.714, 0.100, 0.300]}, pose: [-0.167, -0.845]}
  - {shape: {box: [3.714, 0.100, 0.300]}, pose: [-0.167, 0.845]}
  - {shape: {box: [0.100, 1.590, 0.300]}, pose: [1.640, 0.000]}
  - {shape: {box: [0.100, 1.590, 0.300]}, pose: [-1.974, 0.000]}
  - {shape: {box: [0.280, 0.330, 0.300]}, pose: [-0.140, -0.630]}
  - {shape: {box: [0.280, 0.880, 0.300]}, pose: [-0.140, 0.355]}
