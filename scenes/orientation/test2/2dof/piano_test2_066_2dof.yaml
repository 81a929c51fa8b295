# piano_test2_066: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000074: agent_radius=0.210 kind=bend bar=0.797x0.081 aspect=9.840 corridor=0.651 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.548 m past it), where a bar at its start yaw (along x, 0.797 m long) overlaps the walls of the 0.651 m leg: no placement unturned is in the goal
name: piano_test2_066_2dof
bounds: [-0.476, -0.476, 2.565, 2.107]
robot: robots/disc_agent_r210.urdf
agent_start: [2.125, 0.000]
object: {name: bar, shape: {box: [0.797, 0.081, 0.100]}, start: [1.347, -0.265], mass: 0.3}
goal: {center: [-0.000, 1.024], size: [0.631, 0.300]}
obstacles:
  - {shape: {box: [2.190, 0.100, 0.300]}, pose: [1.420, -0.376]}
  - {shape: {box: [2.190, 0.100, 0.300]}, pose: [1.420, 0.376]}
  - {shape: {box: [0.100, 0.651, 0.300]}, pose: [2.465, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.376, -0.376]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.376, 0.376]}
  - {shape: {box: [0.851, 0.100, 0.300]}, pose: [-0.000, -0.376]}
  - {shape: {box: [0.100, 0.851, 0.300]}, pose: [-0.376, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.376, 0.376]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.376, 0.376]}
  - {shape: {box: [0.100, 1.631, 0.300]}, pose: [0.376, 1.141]}
  - {shape: {box: [0.100, 1.631, 0.300]}, pose: [-0.376, 1.141]}
  - {shape: {box: [0.851, 0.100, 0.300]}, pose: [-0.000, 2.007]}
