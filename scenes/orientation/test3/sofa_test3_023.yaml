# sofa_test3_023: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000024: agent_radius=0.210 box=0.825x0.292 doorway=0.460 wall=0.182 yaw=1.671 rooms=1.800+1.725x1.800
# feasible by reference: reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 2085793 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.788 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.794 m) puts it wholly past the wall
# reference: a way with grasp end+, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 2085793 nodes expanded)
name: sofa_test3_023
bounds: [-2.057, -1.050, 1.950, 1.050]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.523, 0.542]
object: {name: bar, shape: {box: [0.825, 0.292, 0.100]}, start: [0.900, -0.141, 1.671], mass: 0.3}
goal: {center: [-0.945, -0.066], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.907, 0.100, 0.300]}, pose: [-0.053, 0.950]}
  - {shape: {box: [3.907, 0.100, 0.300]}, pose: [-0.053, -0.950]}
  - {shape: {box: [0.100, 1.800, 0.300]}, pose: [1.850, -0.000]}
  - {shape: {box: [0.100, 1.800, 0.300]}, pose: [-1.957, -0.000]}
  - {shape: {box: [0.182, 0.736, 0.300]}, pose: [-0.091, 0.532]}
  - {shape: {box: [0.182, 0.604, 0.300]}, pose: [-0.091, -0.598]}
