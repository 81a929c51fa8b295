# sofa_test3_004: orientation test3 problem of `regrasp scenes --family sofa --set test3`.
# sofa seed 3000004: agent_radius=0.150 box=0.440x0.227 doorway=0.340 wall=0.164 yaw=1.687 rooms=1.372+1.340x1.372
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1594128 nodes expanded)
# needs a turn: at its start yaw the box spans a|sin| + b|cos| >= 0.420 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.584 m) puts it wholly past the wall
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 1594128 nodes expanded)
name: sofa_test3_004
bounds: [-1.522, -0.836, 1.654, 0.836]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-0.337, 0.381]
object: {name: bar, shape: {box: [0.440, 0.227, 0.100]}, start: [-0.686, -0.029, 1.687], mass: 0.3}
goal: {center: [0.734, -0.410], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.076, 0.100, 0.300]}, pose: [0.066, -0.736]}
  - {shape: {box: [3.076, 0.100, 0.300]}, pose: [0.066, 0.736]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [-1.422, 0.000]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [1.554, 0.000]}
  - {shape: {box: [0.164, 0.106, 0.300]}, pose: [0.082, -0.633]}
  - {shape: {box: [0.164, 0.926, 0.300]}, pose: [0.082, 0.223]}
