# sofa_test_034: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000035: agent_radius=0.150 box=0.448x0.204 doorway=0.340 wall=0.199 yaw=1.656 rooms=1.338+1.348x1.338
# feasible by reference: reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1515350 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.428 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.623 m) puts it wholly past the wall
# reference: a way with grasp end+, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1515350 nodes expanded)
name: sofa_test_034
bounds: [-1.697, -0.819, 1.488, 0.819]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [0.958, -0.319]
object: {name: bar, shape: {box: [0.448, 0.204, 0.100]}, start: [0.669, 0.234, -1.656], mass: 0.3}
goal: {center: [-0.773, 0.255], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.085, 0.100, 0.300]}, pose: [-0.105, -0.719]}
  - {shape: {box: [3.085, 0.100, 0.300]}, pose: [-0.105, 0.719]}
  - {shape: {box: [0.100, 1.338, 0.300]}, pose: [1.388, 0.000]}
  - {shape: {box: [0.100, 1.338, 0.300]}, pose: [-1.597, 0.000]}
  - {shape: {box: [0.199, 0.754, 0.300]}, pose: [-0.100, -0.292]}
  - {shape: {box: [0.199, 0.244, 0.300]}, pose: [-0.100, 0.547]}
