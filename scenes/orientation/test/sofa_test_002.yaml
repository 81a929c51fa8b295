# sofa_test_002: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000002: agent_radius=0.120 box=0.436x0.176 doorway=0.280 wall=0.233 yaw=1.647 rooms=1.236+1.336x1.236
# feasible by reference: reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1308806 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.416 m along y, more than the 0.280 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.651 m) puts it wholly past the wall
# reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1308806 nodes expanded)
name: sofa_test_002
bounds: [-1.386, -0.768, 1.719, 0.768]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.016, 0.143]
object: {name: bar, shape: {box: [0.436, 0.176, 0.100]}, start: [-0.618, 0.003, 1.647], mass: 0.3}
goal: {center: [0.801, 0.359], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.005, 0.100, 0.300]}, pose: [0.167, -0.668]}
  - {shape: {box: [3.005, 0.100, 0.300]}, pose: [0.167, 0.668]}
  - {shape: {box: [0.100, 1.236, 0.300]}, pose: [-1.286, 0.000]}
  - {shape: {box: [0.100, 1.236, 0.300]}, pose: [1.619, 0.000]}
  - {shape: {box: [0.233, 0.837, 0.300]}, pose: [0.117, -0.200]}
  - {shape: {box: [0.233, 0.119, 0.300]}, pose: [0.117, 0.559]}
