# sofa_test2_053: orientation test2 problem of `regrasp scenes --family sofa --set test2`.
# sofa seed 2000054: agent_radius=0.140 box=0.572x0.221 doorway=0.320 wall=0.225 yaw=1.509 rooms=1.422+1.472x1.422
# feasible by reference: reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1595891 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.546 m along y, more than the 0.320 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.711 m) puts it wholly past the wall
# reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1595891 nodes expanded)
name: sofa_test2_053
bounds: [-1.847, -0.861, 1.572, 0.861]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.369, -0.505]
object: {name: bar, shape: {box: [0.572, 0.221, 0.100]}, start: [0.711, 0.058, -1.509], mass: 0.3}
goal: {center: [-0.861, 0.161], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.138, -0.761]}
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.138, 0.761]}
  - {shape: {box: [0.100, 1.422, 0.300]}, pose: [1.472, 0.000]}
  - {shape: {box: [0.100, 1.422, 0.300]}, pose: [-1.747, 0.000]}
  - {shape: {box: [0.225, 0.712, 0.300]}, pose: [-0.113, -0.355]}
  - {shape: {box: [0.225, 0.390, 0.300]}, pose: [-0.113, 0.516]}
