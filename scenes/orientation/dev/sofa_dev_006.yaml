# sofa_dev_006: orientation dev problem of `regrasp scenes --family sofa --set dev`.
# sofa seed 7: agent_radius=0.250 box=0.640x0.258 doorway=0.540 wall=0.251 yaw=1.608 rooms=1.700+1.540x1.700
# feasible by reference: reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1940411 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.771 m) puts it wholly past the wall
# reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1940411 nodes expanded)
name: sofa_dev_006
bounds: [-1.850, -1.000, 1.941, 1.000]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.502, 0.464]
object: {name: bar, shape: {box: [0.640, 0.258, 0.100]}, start: [-0.850, -0.081, -1.608], mass: 0.3}
goal: {center: [0.921, -0.325], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.691, 0.100, 0.300]}, pose: [0.045, 0.900]}
  - {shape: {box: [3.691, 0.100, 0.300]}, pose: [0.045, -0.900]}
  - {shape: {box: [0.100, 1.700, 0.300]}, pose: [-1.750, -0.000]}
  - {shape: {box: [0.100, 1.700, 0.300]}, pose: [1.841, -0.000]}
  - {shape: {box: [0.251, 0.905, 0.300]}, pose: [0.126, 0.397]}
  - {shape: {box: [0.251, 0.255, 0.300]}, pose: [0.126, -0.722]}
