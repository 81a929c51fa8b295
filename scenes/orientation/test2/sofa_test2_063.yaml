# sofa_test2_063: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000065: agent_radius=0.180 box=0.601x0.249 doorway=0.400 wall=0.207 yaw=1.277 rooms=1.548+1.501x1.548
# feasible by reference: reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1772566 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.574 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.708 m) puts it wholly past the wall
# reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 1772566 nodes expanded)
name: sofa_test2_063
bounds: [-1.698, -0.924, 1.858, 0.924]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-1.253, -0.500]
object: {name: bar, shape: {box: [0.601, 0.249, 0.100]}, start: [-0.774, 0.080, -1.277], mass: 0.3}
goal: {center: [0.857, 0.156], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.456, 0.100, 0.300]}, pose: [0.080, 0.824]}
  - {shape: {box: [3.456, 0.100, 0.300]}, pose: [0.080, -0.824]}
  - {shape: {box: [0.100, 1.548, 0.300]}, pose: [-1.598, -0.000]}
  - {shape: {box: [0.100, 1.548, 0.300]}, pose: [1.758, -0.000]}
  - {shape: {box: [0.207, 0.418, 0.300]}, pose: [0.104, 0.565]}
  - {shape: {box: [0.207, 0.730, 0.300]}, pose: [0.104, -0.409]}
