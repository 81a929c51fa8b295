# turned-slot_test2_049: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000056: agent_radius=0.180 bar=1.021x0.150 aspect=6.807 slot=0.202x0.766 yaw=0.060 room=3.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.105 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 3.438 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_049_2dof
bounds: [-1.933, -2.699, 1.933, 1.933]
robot: robots/disc_agent_r180.urdf
agent_start: [1.422, 0.564]
object: {name: bar, shape: {box: [1.021, 0.150, 0.100]}, start: [0.229, 0.458, -0.060], mass: 0.3}
goal: {center: [-0.547, -1.938], size: [0.202, 0.100]}
obstacles:
  - {shape: {box: [3.766, 0.100, 0.300]}, pose: [0.000, 1.833]}
  - {shape: {box: [0.100, 3.566, 0.300]}, pose: [-1.833, -0.000]}
  - {shape: {box: [0.100, 3.566, 0.300]}, pose: [1.833, -0.000]}
  - {shape: {box: [1.235, 0.866, 0.300]}, pose: [-1.266, -2.216]}
  - {shape: {box: [2.329, 0.866, 0.300]}, pose: [0.718, -2.216]}
  - {shape: {box: [0.202, 0.100, 0.300]}, pose: [-0.547, -2.599]}
