# sofa_test3_040: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000041: agent_radius=0.230 box=0.600x0.319 doorway=0.500 wall=0.265 yaw=1.481 rooms=1.752+1.500x1.752
# feasible by reference: reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 2227418 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.765 m) puts it wholly past the wall
# reference: a way with grasp end-, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 2227418 nodes expanded)
name: sofa_test3_040
bounds: [-1.915, -1.026, 1.902, 1.026]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [0.983, 0.461]
object: {name: bar, shape: {box: [0.600, 0.319, 0.100]}, start: [0.876, -0.150, -1.481], mass: 0.3}
goal: {center: [-0.915, -0.153], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.717, 0.100, 0.300]}, pose: [-0.007, -0.926]}
  - {shape: {box: [3.717, 0.100, 0.300]}, pose: [-0.007, 0.926]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [1.802, 0.000]}
  - {shape: {box: [0.100, 1.752, 0.300]}, pose: [-1.815, 0.000]}
  - {shape: {box: [0.265, 0.473, 0.300]}, pose: [-0.133, -0.640]}
  - {shape: {box: [0.265, 0.779, 0.300]}, pose: [-0.133, 0.487]}
