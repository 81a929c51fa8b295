# piano_test2_007: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000009: agent_radius=0.230 kind=room bar=0.871x0.207 aspect=4.208 corridor=0.751 room=1.400
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.064 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.084 m), carries it into the room (half side 0.700 m >= 0.617 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.586 m past it), where a bar at its start yaw (along x, 0.871 m long) overlaps the walls of the 0.751 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 166105 nodes expanded)
name: piano_test2_007
bounds: [-0.850, -2.694, 3.053, 0.850]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.593, -0.000]
object: {name: bar, shape: {box: [0.871, 0.207, 0.100]}, start: [1.757, -0.252], mass: 0.3}
goal: {center: [-0.000, -1.436], size: [0.731, 0.300]}
obstacles:
  - {shape: {box: [2.303, 0.100, 0.300]}, pose: [1.851, 0.426]}
  - {shape: {box: [2.303, 0.100, 0.300]}, pose: [1.851, -0.426]}
  - {shape: {box: [0.100, 0.751, 0.300]}, pose: [2.953, -0.000]}
  - {shape: {box: [0.100, 0.424, 0.300]}, pose: [0.750, 0.588]}
  - {shape: {box: [0.100, 0.424, 0.300]}, pose: [0.750, -0.588]}
  - {shape: {box: [1.600, 0.100, 0.300]}, pose: [-0.000, 0.750]}
  - {shape: {box: [0.100, 1.600, 0.300]}, pose: [-0.750, -0.000]}
  - {shape: {box: [0.424, 0.100, 0.300]}, pose: [0.588, -0.750]}
  - {shape: {box: [0.424, 0.100, 0.300]}, pose: [-0.588, -0.750]}
  - {shape: {box: [0.100, 1.844, 0.300]}, pose: [0.426, -1.622]}
  - {shape: {box: [0.100, 1.844, 0.300]}, pose: [-0.426, -1.622]}
  - {shape: {box: [0.951, 0.100, 0.300]}, pose: [-0.000, -2.594]}
