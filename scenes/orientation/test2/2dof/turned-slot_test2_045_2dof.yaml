# turned-slot_test2_045: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000050: agent_radius=0.190 bar=1.020x0.144 aspect=7.083 slot=0.182x0.762 yaw=0.902 room=3.662
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.102 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 51.681 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_045_2dof
bounds: [-1.981, -2.743, 1.981, 1.981]
robot: robots/disc_agent_r190.urdf
agent_start: [0.163, -0.216]
object: {name: bar, shape: {box: [1.020, 0.144, 0.100]}, start: [0.787, 0.770, 0.902], mass: 0.3}
goal: {center: [-0.701, -1.983], size: [0.182, 0.100]}
obstacles:
  - {shape: {box: [3.862, 0.100, 0.300]}, pose: [-0.000, 1.881]}
  - {shape: {box: [0.100, 3.662, 0.300]}, pose: [1.881, -0.000]}
  - {shape: {box: [0.100, 3.662, 0.300]}, pose: [-1.881, -0.000]}
  - {shape: {box: [2.541, 0.862, 0.300]}, pose: [0.661, -2.262]}
  - {shape: {box: [1.139, 0.862, 0.300]}, pose: [-1.362, -2.262]}
  - {shape: {box: [0.182, 0.100, 0.300]}, pose: [-0.701, -2.643]}
