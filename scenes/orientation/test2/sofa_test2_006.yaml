# sofa_test2_006: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000006: agent_radius=0.180 box=0.721x0.318 doorway=0.400 wall=0.105 yaw=1.280 rooms=1.730+1.621x1.730
# feasible by reference: reference: a way with grasp end+, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 2124131 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.689 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.665 m) puts it wholly past the wall
# reference: a way with grasp end+, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 2124131 nodes expanded)
name: sofa_test2_006
bounds: [-1.880, -1.015, 1.876, 1.015]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-0.550, -0.562]
object: {name: bar, shape: {box: [0.721, 0.318, 0.100]}, start: [-0.865, 0.332, -1.280], mass: 0.3}
goal: {center: [0.815, -0.301], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.656, 0.100, 0.300]}, pose: [-0.002, 0.915]}
  - {shape: {box: [3.656, 0.100, 0.300]}, pose: [-0.002, -0.915]}
  - {shape: {box: [0.100, 1.730, 0.300]}, pose: [-1.780, -0.000]}
  - {shape: {box: [0.100, 1.730, 0.300]}, pose: [1.776, -0.000]}
  - {shape: {box: [0.105, 0.966, 0.300]}, pose: [0.053, 0.382]}
  - {shape: {box: [0.105, 0.364, 0.300]}, pose: [0.053, -0.683]}
