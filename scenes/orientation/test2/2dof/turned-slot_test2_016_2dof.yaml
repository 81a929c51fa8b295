# turned-slot_test2_016: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000018: agent_radius=0.250 bar=0.755x0.133 aspect=5.677 slot=0.185x0.625 yaw=-0.279 room=3.284
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.097 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 15.986 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_016_2dof
bounds: [-1.792, -1.792, 1.792, 2.417]
robot: robots/disc_agent_r250.urdf
agent_start: [0.993, 0.154]
object: {name: bar, shape: {box: [0.755, 0.133, 0.100]}, start: [0.999, -0.962, 0.279], mass: 0.3}
goal: {center: [-0.337, 1.789], size: [0.185, 0.100]}
obstacles:
  - {shape: {box: [3.484, 0.100, 0.300]}, pose: [-0.000, -1.692]}
  - {shape: {box: [0.100, 3.284, 0.300]}, pose: [1.692, 0.000]}
  - {shape: {box: [0.100, 3.284, 0.300]}, pose: [-1.692, 0.000]}
  - {shape: {box: [1.987, 0.725, 0.300]}, pose: [0.749, 2.005]}
  - {shape: {box: [1.313, 0.725, 0.300]}, pose: [-1.086, 2.005]}
  - {shape: {box: [0.185, 0.100, 0.300]}, pose: [-0.337, 2.317]}
