# piano_test2_070: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000078: agent_radius=0.190 kind=bend bar=0.823x0.094 aspect=8.755 corridor=0.624 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.562 m past it), where a bar at its start yaw (along x, 0.823 m long) overlaps the walls of the 0.624 m leg: no placement unturned is in the goal
name: piano_test2_070_2dof
bounds: [-2.314, -0.462, 0.462, 2.092]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.894, 0.000]
object: {name: bar, shape: {box: [0.823, 0.094, 0.100]}, start: [-1.123, -0.245], mass: 0.3}
goal: {center: [0.000, 1.024], size: [0.604, 0.300]}
obstacles:
  - {shape: {box: [1.952, 0.100, 0.300]}, pose: [-1.288, -0.362]}
  - {shape: {box: [1.952, 0.100, 0.300]}, pose: [-1.288, 0.362]}
  - {shape: {box: [0.100, 0.624, 0.300]}, pose: [-2.214, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.362, -0.362]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.362, 0.362]}
  - {shape: {box: [0.824, 0.100, 0.300]}, pose: [0.000, -0.362]}
  - {shape: {box: [0.100, 0.824, 0.300]}, pose: [0.362, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.362, 0.362]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.362, 0.362]}
  - {shape: {box: [0.100, 1.630, 0.300]}, pose: [-0.362, 1.127]}
  - {shape: {box: [0.100, 1.630, 0.300]}, pose: [0.362, 1.127]}
  - {shape: {box: [0.824, 0.100, 0.300]}, pose: [0.000, 1.992]}
