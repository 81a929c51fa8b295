# turned-slot_test_027: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000030: agent_radius=0.250 bar=1.074x0.178 aspect=6.034 slot=0.222x0.806 yaw=-0.514 room=3.986
# feasible by reference: reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 22057052 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.119 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.450 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 22057052 nodes expanded)
name: turned-slot_test_027
bounds: [-2.143, -2.143, 2.143, 2.949]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.576, -0.860]
object: {name: bar, shape: {box: [1.074, 0.178, 0.100]}, start: [1.020, -0.984, 0.514], mass: 0.3}
goal: {center: [-0.292, 2.162], size: [0.222, 0.100]}
obstacles:
  - {shape: {box: [4.186, 0.100, 0.300]}, pose: [-0.000, -2.043]}
  - {shape: {box: [0.100, 3.986, 0.300]}, pose: [2.043, 0.000]}
  - {shape: {box: [0.100, 3.986, 0.300]}, pose: [-2.043, 0.000]}
  - {shape: {box: [2.274, 0.906, 0.300]}, pose: [0.956, 2.446]}
  - {shape: {box: [1.690, 0.906, 0.300]}, pose: [-1.248, 2.446]}
  - {shape: {box: [0.222, 0.100, 0.300]}, pose: [-0.292, 2.849]}
