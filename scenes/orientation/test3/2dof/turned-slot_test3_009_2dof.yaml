# turned-slot_test3_009: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000009: agent_radius=0.100 bar=0.990x0.126 aspect=7.857 slot=0.172x0.738 yaw=0.966 room=3.438
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.093 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 55.348 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_009_2dof
bounds: [-1.869, -2.607, 1.869, 1.869]
robot: robots/disc_agent_r100.urdf
agent_start: [0.539, -1.158]
object: {name: bar, shape: {box: [0.990, 0.126, 0.100]}, start: [-0.327, -0.791, -0.966], mass: 0.3}
goal: {center: [-0.512, -1.862], size: [0.172, 0.100]}
obstacles:
  - {shape: {box: [3.638, 0.100, 0.300]}, pose: [0.000, 1.769]}
  - {shape: {box: [0.100, 3.438, 0.300]}, pose: [-1.769, -0.000]}
  - {shape: {box: [0.100, 3.438, 0.300]}, pose: [1.769, -0.000]}
  - {shape: {box: [1.221, 0.838, 0.300]}, pose: [-1.209, -2.138]}
  - {shape: {box: [2.245, 0.838, 0.300]}, pose: [0.697, -2.138]}
  - {shape: {box: [0.172, 0.100, 0.300]}, pose: [-0.512, -2.507]}
