# turned-slot_test3_011: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000011: agent_radius=0.240 bar=1.021x0.114 aspect=8.956 slot=0.174x0.748 yaw=0.659 room=3.466
# feasible by reference: reference: a way with grasp end+, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 15453303 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.060 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.758 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 15453303 nodes expanded)
name: turned-slot_test3_011
bounds: [-1.883, -2.631, 1.883, 1.883]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.897, 0.344]
object: {name: bar, shape: {box: [1.021, 0.114, 0.100]}, start: [-0.742, 0.496, -0.659], mass: 0.3}
goal: {center: [-0.029, -1.870], size: [0.174, 0.100]}
obstacles:
  - {shape: {box: [3.666, 0.100, 0.300]}, pose: [0.000, 1.783]}
  - {shape: {box: [0.100, 3.466, 0.300]}, pose: [-1.783, -0.000]}
  - {shape: {box: [0.100, 3.466, 0.300]}, pose: [1.783, -0.000]}
  - {shape: {box: [1.717, 0.848, 0.300]}, pose: [-0.975, -2.157]}
  - {shape: {box: [1.775, 0.848, 0.300]}, pose: [0.946, -2.157]}
  - {shape: {box: [0.174, 0.100, 0.300]}, pose: [-0.029, -2.531]}
