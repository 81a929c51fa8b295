# turned-slot_test2_026: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000030: agent_radius=0.230 bar=1.002x0.203 aspect=4.936 slot=0.257x0.783 yaw=0.660 room=3.568
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.132 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.815 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_026_2dof
bounds: [-1.934, -1.934, 1.934, 2.717]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.695, 0.424]
object: {name: bar, shape: {box: [1.002, 0.203, 0.100]}, start: [-0.737, -0.651, 0.660], mass: 0.3}
goal: {center: [0.756, 1.966], size: [0.257, 0.100]}
obstacles:
  - {shape: {box: [3.768, 0.100, 0.300]}, pose: [0.000, -1.834]}
  - {shape: {box: [0.100, 3.568, 0.300]}, pose: [-1.834, 0.000]}
  - {shape: {box: [0.100, 3.568, 0.300]}, pose: [1.834, 0.000]}
  - {shape: {box: [2.512, 0.883, 0.300]}, pose: [-0.628, 2.226]}
  - {shape: {box: [1.000, 0.883, 0.300]}, pose: [1.384, 2.226]}
  - {shape: {box: [0.257, 0.100, 0.300]}, pose: [0.756, 2.617]}
