# turned-slot_test2_057: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000064: agent_radius=0.140 bar=1.190x0.135 aspect=8.815 slot=0.195x0.843 yaw=-0.460 room=3.436
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.098 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.060 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 26.356 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_057_2dof
bounds: [-1.868, -2.711, 1.868, 1.868]
robot: robots/disc_agent_r140.urdf
agent_start: [0.633, -0.489]
object: {name: bar, shape: {box: [1.190, 0.135, 0.100]}, start: [-0.540, 1.123, -0.460], mass: 0.3}
goal: {center: [0.332, -1.866], size: [0.195, 0.100]}
obstacles:
  - {shape: {box: [3.636, 0.100, 0.300]}, pose: [-0.000, 1.768]}
  - {shape: {box: [0.100, 3.436, 0.300]}, pose: [1.768, -0.000]}
  - {shape: {box: [0.100, 3.436, 0.300]}, pose: [-1.768, -0.000]}
  - {shape: {box: [1.389, 0.943, 0.300]}, pose: [1.124, -2.190]}
  - {shape: {box: [2.053, 0.943, 0.300]}, pose: [-0.792, -2.190]}
  - {shape: {box: [0.195, 0.100, 0.300]}, pose: [0.332, -2.611]}
