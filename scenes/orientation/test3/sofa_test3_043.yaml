# sofa_test3_043: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000044: agent_radius=0.200 box=0.578x0.247 doorway=0.440 wall=0.130 yaw=1.287 rooms=1.564+1.478x1.564
# feasible by reference: reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 1798816 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.552 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.619 m) puts it wholly past the wall
# reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 1798816 nodes expanded)
name: sofa_test3_043
bounds: [-1.758, -0.932, 1.714, 0.932]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [1.275, -0.467]
object: {name: bar, shape: {box: [0.578, 0.247, 0.100]}, start: [0.782, -0.079, 1.287], mass: 0.3}
goal: {center: [-0.769, -0.091], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.372, 0.100, 0.300]}, pose: [-0.022, 0.832]}
  - {shape: {box: [3.372, 0.100, 0.300]}, pose: [-0.022, -0.832]}
  - {shape: {box: [0.100, 1.564, 0.300]}, pose: [1.614, -0.000]}
  - {shape: {box: [0.100, 1.564, 0.300]}, pose: [-1.658, -0.000]}
  - {shape: {box: [0.130, 0.653, 0.300]}, pose: [-0.065, 0.456]}
  - {shape: {box: [0.130, 0.471, 0.300]}, pose: [-0.065, -0.547]}
