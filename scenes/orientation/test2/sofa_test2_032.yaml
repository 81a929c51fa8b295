# sofa_test2_032: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000033: agent_radius=0.170 box=0.590x0.275 doorway=0.380 wall=0.223 yaw=1.799 rooms=1.568+1.490x1.568
# feasible by reference: reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1849623 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.563 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.718 m) puts it wholly past the wall
# reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 1849623 nodes expanded)
name: sofa_test2_032
bounds: [-1.863, -0.934, 1.718, 0.934]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [0.230, -0.440]
object: {name: bar, shape: {box: [0.590, 0.275, 0.100]}, start: [0.784, -0.148, 1.799], mass: 0.3}
goal: {center: [-0.868, 0.281], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.481, 0.100, 0.300]}, pose: [-0.073, 0.834]}
  - {shape: {box: [3.481, 0.100, 0.300]}, pose: [-0.073, -0.834]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [1.618, -0.000]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [-1.763, -0.000]}
  - {shape: {box: [0.223, 0.313, 0.300]}, pose: [-0.112, 0.628]}
  - {shape: {box: [0.223, 0.875, 0.300]}, pose: [-0.112, -0.347]}
