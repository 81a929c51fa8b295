# sofa_test2_060: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000062: agent_radius=0.250 box=0.640x0.264 doorway=0.540 wall=0.275 yaw=1.420 rooms=1.710+1.540x1.710
# feasible by reference: reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1639851 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.795 m) puts it wholly past the wall
# reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 1639851 nodes expanded)
name: sofa_test2_060
bounds: [-1.860, -1.005, 1.965, 1.005]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.929, 0.441]
object: {name: bar, shape: {box: [0.640, 0.264, 0.100]}, start: [-0.855, -0.398, -1.420], mass: 0.3}
goal: {center: [0.945, 0.447], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.725, 0.100, 0.300]}, pose: [0.052, 0.905]}
  - {shape: {box: [3.725, 0.100, 0.300]}, pose: [0.052, -0.905]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [-1.760, -0.000]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [1.865, -0.000]}
  - {shape: {box: [0.275, 0.138, 0.300]}, pose: [0.138, 0.786]}
  - {shape: {box: [0.275, 1.032, 0.300]}, pose: [0.138, -0.339]}
