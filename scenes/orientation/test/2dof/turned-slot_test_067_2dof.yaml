# turned-slot_test_067: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000073: agent_radius=0.120 bar=0.869x0.181 aspect=4.801 slot=0.217x0.706 yaw=-1.068 room=3.168
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.121 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 61.192 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_067_2dof
bounds: [-1.734, -2.440, 1.734, 1.734]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.402, -0.344]
object: {name: bar, shape: {box: [0.869, 0.181, 0.100]}, start: [-0.924, 0.060, -1.068], mass: 0.3}
goal: {center: [0.188, -1.755], size: [0.217, 0.100]}
obstacles:
  - {shape: {box: [3.368, 0.100, 0.300]}, pose: [-0.000, 1.634]}
  - {shape: {box: [0.100, 3.168, 0.300]}, pose: [1.634, -0.000]}
  - {shape: {box: [0.100, 3.168, 0.300]}, pose: [-1.634, -0.000]}
  - {shape: {box: [1.388, 0.806, 0.300]}, pose: [0.990, -1.987]}
  - {shape: {box: [1.764, 0.806, 0.300]}, pose: [-0.802, -1.987]}
  - {shape: {box: [0.217, 0.100, 0.300]}, pose: [0.188, -2.340]}
