# sofa_test3_063: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000064: agent_radius=0.250 box=0.640x0.338 doorway=0.540 wall=0.105 yaw=1.487 rooms=1.838+1.540x1.838
# feasible by reference: reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 2309045 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.625 m) puts it wholly past the wall
# reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 2309045 nodes expanded)
name: sofa_test3_063
bounds: [-1.988, -1.069, 1.795, 1.069]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-1.019, 0.338]
object: {name: bar, shape: {box: [0.640, 0.338, 0.100]}, start: [-0.919, -0.421, -1.487], mass: 0.3}
goal: {center: [0.775, 0.192], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.683, 0.100, 0.300]}, pose: [-0.097, 0.969]}
  - {shape: {box: [3.683, 0.100, 0.300]}, pose: [-0.097, -0.969]}
  - {shape: {box: [0.100, 1.838, 0.300]}, pose: [-1.888, -0.000]}
  - {shape: {box: [0.100, 1.838, 0.300]}, pose: [1.695, -0.000]}
  - {shape: {box: [0.105, 0.457, 0.300]}, pose: [0.053, 0.691]}
  - {shape: {box: [0.105, 0.841, 0.300]}, pose: [0.053, -0.499]}
