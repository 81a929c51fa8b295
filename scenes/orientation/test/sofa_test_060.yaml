# sofa_test_060: orientation test problem of `regrasp scenes --family sofa --set test`.
# sofa seed 1000061: agent_radius=0.200 box=0.628x0.255 doorway=0.440 wall=0.294 yaw=1.503 rooms=1.606+1.528x1.606
# feasible by reference: reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1855215 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.600 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.808 m) puts it wholly past the wall
# reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 1855215 nodes expanded)
name: sofa_test_060
bounds: [-1.756, -0.953, 1.972, 0.953]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-0.435, -0.430]
object: {name: bar, shape: {box: [0.628, 0.255, 0.100]}, start: [-0.803, 0.113, -1.503], mass: 0.3}
goal: {center: [0.958, 0.161], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.628, 0.100, 0.300]}, pose: [0.108, 0.853]}
  - {shape: {box: [3.628, 0.100, 0.300]}, pose: [0.108, -0.853]}
  - {shape: {box: [0.100, 1.606, 0.300]}, pose: [-1.656, -0.000]}
  - {shape: {box: [0.100, 1.606, 0.300]}, pose: [1.872, -0.000]}
  - {shape: {box: [0.294, 0.422, 0.300]}, pose: [0.147, 0.592]}
  - {shape: {box: [0.294, 0.744, 0.300]}, pose: [0.147, -0.431]}
