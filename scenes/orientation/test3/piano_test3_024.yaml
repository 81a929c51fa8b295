# piano_test3_024: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000027: agent_radius=0.180 kind=room bar=0.751x0.116 aspect=6.474 corridor=0.624 room=1.084
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.128 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.148 m), carries it into the room (half side 0.542 m >= 0.478 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.526 m past it), where a bar at its start yaw (along x, 0.751 m long) overlaps the walls of the 0.624 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 108463 nodes expanded)
name: piano_test3_024
bounds: [-0.692, -0.692, 2.778, 2.326]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.368, 0.000]
object: {name: bar, shape: {box: [0.751, 0.116, 0.100]}, start: [1.643, -0.234], mass: 0.3}
goal: {center: [-0.000, 1.218], size: [0.604, 0.300]}
obstacles:
  - {shape: {box: [2.186, 0.100, 0.300]}, pose: [1.635, -0.362]}
  - {shape: {box: [2.186, 0.100, 0.300]}, pose: [1.635, 0.362]}
  - {shape: {box: [0.100, 0.624, 0.300]}, pose: [2.678, 0.000]}
  - {shape: {box: [0.100, 0.330, 0.300]}, pose: [0.592, -0.477]}
  - {shape: {box: [0.100, 0.330, 0.300]}, pose: [0.592, 0.477]}
  - {shape: {box: [1.284, 0.100, 0.300]}, pose: [-0.000, -0.592]}
  - {shape: {box: [0.100, 1.284, 0.300]}, pose: [-0.592, 0.000]}
  - {shape: {box: [0.330, 0.100, 0.300]}, pose: [0.477, 0.592]}
  - {shape: {box: [0.330, 0.100, 0.300]}, pose: [-0.477, 0.592]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [0.362, 1.359]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [-0.362, 1.359]}
  - {shape: {box: [0.824, 0.100, 0.300]}, pose: [-0.000, 2.226]}
