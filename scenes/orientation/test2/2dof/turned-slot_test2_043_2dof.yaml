# turned-slot_test2_043: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000048: agent_radius=0.140 bar=0.643x0.094 aspect=6.840 slot=0.138x0.549 yaw=0.223 room=2.714
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.077 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 12.777 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_043_2dof
bounds: [-1.507, -2.056, 1.507, 1.507]
robot: robots/disc_agent_r140.urdf
agent_start: [-0.146, 0.414]
object: {name: bar, shape: {box: [0.643, 0.094, 0.100]}, start: [0.647, 0.606, 0.223], mass: 0.3}
goal: {center: [-0.636, -1.484], size: [0.138, 0.100]}
obstacles:
  - {shape: {box: [2.914, 0.100, 0.300]}, pose: [-0.000, 1.407]}
  - {shape: {box: [0.100, 2.714, 0.300]}, pose: [1.407, -0.000]}
  - {shape: {box: [0.100, 2.714, 0.300]}, pose: [-1.407, -0.000]}
  - {shape: {box: [2.024, 0.649, 0.300]}, pose: [0.445, -1.682]}
  - {shape: {box: [0.752, 0.649, 0.300]}, pose: [-1.081, -1.682]}
  - {shape: {box: [0.138, 0.100, 0.300]}, pose: [-0.636, -1.956]}
