# turned-slot_test_055: orientation test problem of `regrasp scenes --family turned-slot --set test`. The 2-DoF twin.
# turned-slot seed 1000061: agent_radius=0.150 bar=0.733x0.075 aspect=9.773 slot=0.133x0.585 yaw=0.794 room=2.478
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.068 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.493 deg from the wall, >= 25 deg off the axis
name: turned-slot_test_055_2dof
bounds: [-1.389, -1.389, 1.389, 1.974]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.202, 0.452]
object: {name: bar, shape: {box: [0.733, 0.075, 0.100]}, start: [0.349, 0.315, -0.794], mass: 0.3}
goal: {center: [0.059, 1.357], size: [0.133, 0.100]}
obstacles:
  - {shape: {box: [2.678, 0.100, 0.300]}, pose: [-0.000, -1.289]}
  - {shape: {box: [0.100, 2.478, 0.300]}, pose: [1.289, 0.000]}
  - {shape: {box: [0.100, 2.478, 0.300]}, pose: [-1.289, 0.000]}
  - {shape: {box: [1.214, 0.685, 0.300]}, pose: [0.732, 1.582]}
  - {shape: {box: [1.332, 0.685, 0.300]}, pose: [-0.673, 1.582]}
  - {shape: {box: [0.133, 0.100, 0.300]}, pose: [0.059, 1.874]}
