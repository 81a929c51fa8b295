# sofa_dev_007: orientation dev problem of `regrasp scenes --family sofa --set dev`.
# sofa seed 8: agent_radius=0.170 box=0.695x0.333 doorway=0.430 wall=0.185 yaw=1.337 rooms=1.722+1.595x1.722
# feasible by reference: reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 2188053 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.664 m along y, more than the 0.430 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.732 m) puts it wholly past the wall
# reference: a way with grasp end-, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 2188053 nodes expanded)
name: sofa_dev_007
bounds: [-1.930, -1.011, 1.872, 1.011]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [0.377, -0.376]
object: {name: bar, shape: {box: [0.695, 0.333, 0.100]}, start: [0.861, 0.211, 1.337], mass: 0.3}
goal: {center: [-0.883, 0.182], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.702, 0.100, 0.300]}, pose: [-0.029, 0.911]}
  - {shape: {box: [3.702, 0.100, 0.300]}, pose: [-0.029, -0.911]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [1.772, -0.000]}
  - {shape: {box: [0.100, 1.722, 0.300]}, pose: [-1.830, -0.000]}
  - {shape: {box: [0.185, 0.464, 0.300]}, pose: [-0.093, 0.629]}
  - {shape: {box: [0.185, 0.828, 0.300]}, pose: [-0.093, -0.447]}
