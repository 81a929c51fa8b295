# piano_test2_045: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000050: agent_radius=0.120 kind=room bar=1.100x0.115 aspect=9.565 corridor=0.444 room=1.312
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.069 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.089 m), carries it into the room (half side 0.656 m >= 0.598 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.700 m past it), where a bar at its start yaw (along x, 1.100 m long) overlaps the walls of the 0.444 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 97937 nodes expanded)
name: piano_test2_045
bounds: [-2.676, -0.806, 0.806, 2.781]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-2.326, 0.000]
object: {name: bar, shape: {box: [1.100, 0.115, 0.100]}, start: [-1.486, 0.145], mass: 0.3}
goal: {center: [0.000, 1.506], size: [0.424, 0.300]}
obstacles:
  - {shape: {box: [1.970, 0.100, 0.300]}, pose: [-1.641, -0.272]}
  - {shape: {box: [1.970, 0.100, 0.300]}, pose: [-1.641, 0.272]}
  - {shape: {box: [0.100, 0.444, 0.300]}, pose: [-2.576, 0.000]}
  - {shape: {box: [0.100, 0.534, 0.300]}, pose: [-0.706, -0.489]}
  - {shape: {box: [0.100, 0.534, 0.300]}, pose: [-0.706, 0.489]}
  - {shape: {box: [1.512, 0.100, 0.300]}, pose: [0.000, -0.706]}
  - {shape: {box: [0.100, 1.512, 0.300]}, pose: [0.706, 0.000]}
  - {shape: {box: [0.534, 0.100, 0.300]}, pose: [-0.489, 0.706]}
  - {shape: {box: [0.534, 0.100, 0.300]}, pose: [0.489, 0.706]}
  - {shape: {box: [0.100, 1.975, 0.300]}, pose: [-0.272, 1.644]}
  - {shape: {box: [0.100, 1.975, 0.300]}, pose: [0.272, 1.644]}
  - {shape: {box: [0.644, 0.100, 0.300]}, pose: [0.000, 2.681]}
