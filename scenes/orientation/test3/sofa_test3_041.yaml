# sofa_test3_041: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000042: agent_radius=0.100 box=0.642x0.280 doorway=0.326 wall=0.293 yaw=1.622 rooms=1.494+1.542x1.494
# feasible by reference: reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1763869 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.613 m along y, more than the 0.326 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.814 m) puts it wholly past the wall
# reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 1763869 nodes expanded)
name: sofa_test3_041
bounds: [-1.644, -0.897, 1.985, 0.897]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.859, 0.198]
object: {name: bar, shape: {box: [0.642, 0.280, 0.100]}, start: [-0.747, -0.353, -1.622], mass: 0.3}
goal: {center: [0.964, -0.460], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.529, 0.100, 0.300]}, pose: [0.170, 0.797]}
  - {shape: {box: [3.529, 0.100, 0.300]}, pose: [0.170, -0.797]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [-1.544, -0.000]}
  - {shape: {box: [0.100, 1.494, 0.300]}, pose: [1.885, -0.000]}
  - {shape: {box: [0.293, 1.044, 0.300]}, pose: [0.147, 0.225]}
  - {shape: {box: [0.293, 0.124, 0.300]}, pose: [0.147, -0.685]}
