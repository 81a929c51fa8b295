# piano_test3_015: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000016: agent_radius=0.160 kind=room bar=1.179x0.208 aspect=5.668 corridor=0.643 room=1.584
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.095 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.115 m), carries it into the room (half side 0.792 m >= 0.695 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.740 m past it), where a bar at its start yaw (along x, 1.179 m long) overlaps the walls of the 0.643 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 186698 nodes expanded)
name: piano_test3_015
bounds: [-0.942, -0.942, 3.218, 3.102]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [2.828, 0.000]
object: {name: bar, shape: {box: [1.179, 0.208, 0.100]}, start: [1.908, 0.198], mass: 0.3}
goal: {center: [-0.000, 1.682], size: [0.623, 0.300]}
obstacles:
  - {shape: {box: [2.376, 0.100, 0.300]}, pose: [1.980, -0.372]}
  - {shape: {box: [2.376, 0.100, 0.300]}, pose: [1.980, 0.372]}
  - {shape: {box: [0.100, 0.643, 0.300]}, pose: [3.118, 0.000]}
  - {shape: {box: [0.100, 0.571, 0.300]}, pose: [0.842, -0.607]}
  - {shape: {box: [0.100, 0.571, 0.300]}, pose: [0.842, 0.607]}
  - {shape: {box: [1.784, 0.100, 0.300]}, pose: [-0.000, -0.842]}
  - {shape: {box: [0.100, 1.784, 0.300]}, pose: [-0.842, 0.000]}
  - {shape: {box: [0.571, 0.100, 0.300]}, pose: [0.607, 0.842]}
  - {shape: {box: [0.571, 0.100, 0.300]}, pose: [-0.607, 0.842]}
  - {shape: {box: [0.100, 2.160, 0.300]}, pose: [0.372, 1.872]}
  - {shape: {box: [0.100, 2.160, 0.300]}, pose: [-0.372, 1.872]}
  - {shape: {box: [0.843, 0.100, 0.300]}, pose: [-0.000, 3.002]}
