# turned-slot_test2_051: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000058: agent_radius=0.190 bar=0.809x0.115 aspect=7.035 slot=0.153x0.643 yaw=-0.798 room=2.794
# feasible by reference: reference: a way with grasp end+, 17 yaw step(s) of 2.5 deg (grid 0.020 m, 9843542 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.088 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.722 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 17 yaw step(s) of 2.5 deg (grid 0.020 m, 9843542 nodes expanded)
name: turned-slot_test2_051
bounds: [-1.547, -1.547, 1.547, 2.190]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.473, -0.882]
object: {name: bar, shape: {box: [0.809, 0.115, 0.100]}, start: [-0.447, -0.133, -0.798], mass: 0.3}
goal: {center: [0.024, 1.535], size: [0.153, 0.100]}
obstacles:
  - {shape: {box: [2.994, 0.100, 0.300]}, pose: [0.000, -1.447]}
  - {shape: {box: [0.100, 2.794, 0.300]}, pose: [-1.447, 0.000]}
  - {shape: {box: [0.100, 2.794, 0.300]}, pose: [1.447, 0.000]}
  - {shape: {box: [1.445, 0.743, 0.300]}, pose: [-0.775, 1.769]}
  - {shape: {box: [1.397, 0.743, 0.300]}, pose: [0.799, 1.769]}
  - {shape: {box: [0.153, 0.100, 0.300]}, pose: [0.024, 2.090]}
