# piano_test_027: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000032: agent_radius=0.230 kind=room bar=1.019x0.124 aspect=8.218 corridor=0.731 room=1.428
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.127 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.147 m), carries it into the room (half side 0.714 m >= 0.620 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.660 m past it), where a bar at its start yaw (along x, 1.019 m long) overlaps the walls of the 0.731 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 175615 nodes expanded)
name: piano_test_027
bounds: [-3.265, -2.748, 0.864, 0.864]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-2.805, -0.000]
object: {name: bar, shape: {box: [1.019, 0.124, 0.100]}, start: [-1.895, -0.284], mass: 0.3}
goal: {center: [0.000, -1.524], size: [0.711, 0.300]}
obstacles:
  - {shape: {box: [2.501, 0.100, 0.300]}, pose: [-1.965, 0.416]}
  - {shape: {box: [2.501, 0.100, 0.300]}, pose: [-1.965, -0.416]}
  - {shape: {box: [0.100, 0.731, 0.300]}, pose: [-3.165, -0.000]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.764, 0.590]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.764, -0.590]}
  - {shape: {box: [1.628, 0.100, 0.300]}, pose: [0.000, 0.764]}
  - {shape: {box: [0.100, 1.628, 0.300]}, pose: [0.764, -0.000]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [-0.590, -0.764]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [0.590, -0.764]}
  - {shape: {box: [0.100, 1.884, 0.300]}, pose: [-0.416, -1.656]}
  - {shape: {box: [0.100, 1.884, 0.300]}, pose: [0.416, -1.656]}
  - {shape: {box: [0.931, 0.100, 0.300]}, pose: [0.000, -2.648]}
