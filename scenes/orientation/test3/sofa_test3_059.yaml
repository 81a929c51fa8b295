# sofa_test3_059: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000060: agent_radius=0.100 box=0.857x0.327 doorway=0.422 wall=0.216 yaw=1.274 rooms=1.710+1.757x1.710
# feasible by reference: reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1995695 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.818 m along y, more than the 0.422 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.845 m) puts it wholly past the wall
# reference: a way with grasp end+, 25 yaw step(s) of 2.5 deg (grid 0.020 m, 1995695 nodes expanded)
name: sofa_test3_059
bounds: [-2.123, -1.005, 1.860, 1.005]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [0.909, -0.505]
object: {name: bar, shape: {box: [0.857, 0.327, 0.100]}, start: [0.855, 0.124, 1.274], mass: 0.3}
goal: {center: [-0.994, -0.219], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.883, 0.100, 0.300]}, pose: [-0.131, 0.905]}
  - {shape: {box: [3.883, 0.100, 0.300]}, pose: [-0.131, -0.905]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [1.760, -0.000]}
  - {shape: {box: [0.100, 1.710, 0.300]}, pose: [-2.023, -0.000]}
  - {shape: {box: [0.216, 0.863, 0.300]}, pose: [-0.108, 0.424]}
  - {shape: {box: [0.216, 0.425, 0.300]}, pose: [-0.108, -0.643]}
