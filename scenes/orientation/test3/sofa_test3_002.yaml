# sofa_test3_002: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000002: agent_radius=0.160 box=0.665x0.330 doorway=0.429 wall=0.147 yaw=1.598 rooms=1.684+1.565x1.684
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2052738 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.635 m along y, more than the 0.429 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.679 m) puts it wholly past the wall
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 2052738 nodes expanded)
name: sofa_test3_002
bounds: [-1.834, -0.992, 1.862, 0.992]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-0.271, 0.423]
object: {name: bar, shape: {box: [0.665, 0.330, 0.100]}, start: [-0.842, 0.076, 1.598], mass: 0.3}
goal: {center: [0.830, 0.366], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.596, 0.100, 0.300]}, pose: [0.014, -0.892]}
  - {shape: {box: [3.596, 0.100, 0.300]}, pose: [0.014, 0.892]}
  - {shape: {box: [0.100, 1.684, 0.300]}, pose: [-1.734, 0.000]}
  - {shape: {box: [0.100, 1.684, 0.300]}, pose: [1.762, 0.000]}
  - {shape: {box: [0.147, 0.993, 0.300]}, pose: [0.074, -0.345]}
  - {shape: {box: [0.147, 0.261, 0.300]}, pose: [0.074, 0.711]}
