# piano_test3_002: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000002: agent_radius=0.180 kind=room bar=1.176x0.141 aspect=8.340 corridor=0.620 room=1.500
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.099 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.119 m), carries it into the room (half side 0.750 m >= 0.670 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.738 m past it), where a bar at its start yaw (along x, 1.176 m long) overlaps the walls of the 0.620 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 163470 nodes expanded)
name: piano_test3_002
bounds: [-3.121, -0.900, 0.900, 2.945]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-2.711, 0.000]
object: {name: bar, shape: {box: [1.176, 0.141, 0.100]}, start: [-1.773, 0.220], mass: 0.3}
goal: {center: [0.000, 1.638], size: [0.600, 0.300]}
obstacles:
  - {shape: {box: [2.321, 0.100, 0.300]}, pose: [-1.911, -0.360]}
  - {shape: {box: [2.321, 0.100, 0.300]}, pose: [-1.911, 0.360]}
  - {shape: {box: [0.100, 0.620, 0.300]}, pose: [-3.021, 0.000]}
  - {shape: {box: [0.100, 0.540, 0.300]}, pose: [-0.800, -0.580]}
  - {shape: {box: [0.100, 0.540, 0.300]}, pose: [-0.800, 0.580]}
  - {shape: {box: [1.700, 0.100, 0.300]}, pose: [0.000, -0.800]}
  - {shape: {box: [0.100, 1.700, 0.300]}, pose: [0.800, 0.000]}
  - {shape: {box: [0.540, 0.100, 0.300]}, pose: [-0.580, 0.800]}
  - {shape: {box: [0.540, 0.100, 0.300]}, pose: [0.580, 0.800]}
  - {shape: {box: [0.100, 2.045, 0.300]}, pose: [-0.360, 1.773]}
  - {shape: {box: [0.100, 2.045, 0.300]}, pose: [0.360, 1.773]}
  - {shape: {box: [0.820, 0.100, 0.300]}, pose: [0.000, 2.845]}
