# piano_test3_030: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000033: agent_radius=0.190 kind=room bar=0.955x0.120 aspect=7.958 corridor=0.651 room=1.398
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.628 m past it), where a bar at its start yaw (along x, 0.955 m long) overlaps the walls of the 0.651 m leg: no placement unturned is in the goal
name: piano_test3_030_2dof
bounds: [-0.849, -0.849, 2.762, 2.457]
robot: robots/disc_agent_r190.urdf
agent_start: [2.342, 0.000]
object: {name: bar, shape: {box: [0.955, 0.120, 0.100]}, start: [1.505, -0.246], mass: 0.3}
goal: {center: [-0.000, 1.477], size: [0.631, 0.300]}
obstacles:
  - {shape: {box: [2.013, 0.100, 0.300]}, pose: [1.706, -0.376]}
  - {shape: {box: [2.013, 0.100, 0.300]}, pose: [1.706, 0.376]}
  - {shape: {box: [0.100, 0.651, 0.300]}, pose: [2.662, 0.000]}
  - {shape: {box: [0.100, 0.473, 0.300]}, pose: [0.749, -0.562]}
  - {shape: {box: [0.100, 0.473, 0.300]}, pose: [0.749, 0.562]}
  - {shape: {box: [1.598, 0.100, 0.300]}, pose: [-0.000, -0.749]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [-0.749, 0.000]}
  - {shape: {box: [0.473, 0.100, 0.300]}, pose: [0.562, 0.749]}
  - {shape: {box: [0.473, 0.100, 0.300]}, pose: [-0.562, 0.749]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [0.376, 1.503]}
  - {shape: {box: [0.100, 1.608, 0.300]}, pose: [-0.376, 1.503]}
  - {shape: {box: [0.851, 0.100, 0.300]}, pose: [-0.000, 2.357]}
