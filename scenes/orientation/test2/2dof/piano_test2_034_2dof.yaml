# piano_test2_034: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000038: agent_radius=0.190 kind=room bar=0.671x0.069 aspect=9.725 corridor=0.549 room=1.144
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.486 m past it), where a bar at its start yaw (along x, 0.671 m long) overlaps the walls of the 0.549 m leg: no placement unturned is in the goal
name: piano_test2_034_2dof
bounds: [-2.671, -0.722, 0.722, 2.025]
robot: robots/disc_agent_r190.urdf
agent_start: [-2.251, 0.000]
object: {name: bar, shape: {box: [0.671, 0.069, 0.100]}, start: [-1.555, 0.220], mass: 0.3}
goal: {center: [0.000, 1.208], size: [0.529, 0.300]}
obstacles:
  - {shape: {box: [2.049, 0.100, 0.300]}, pose: [-1.597, -0.325]}
  - {shape: {box: [2.049, 0.100, 0.300]}, pose: [-1.597, 0.325]}
  - {shape: {box: [0.100, 0.549, 0.300]}, pose: [-2.571, 0.000]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.622, -0.473]}
  - {shape: {box: [0.100, 0.397, 0.300]}, pose: [-0.622, 0.473]}
  - {shape: {box: [1.344, 0.100, 0.300]}, pose: [0.000, -0.622]}
  - {shape: {box: [0.100, 1.344, 0.300]}, pose: [0.622, 0.000]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [-0.473, 0.622]}
  - {shape: {box: [0.397, 0.100, 0.300]}, pose: [0.473, 0.622]}
  - {shape: {box: [0.100, 1.303, 0.300]}, pose: [-0.325, 1.224]}
  - {shape: {box: [0.100, 1.303, 0.300]}, pose: [0.325, 1.224]}
  - {shape: {box: [0.749, 0.100, 0.300]}, pose: [0.000, 1.925]}
