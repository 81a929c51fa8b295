# piano_test2_031: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000035: agent_radius=0.230 kind=room bar=1.035x0.121 aspect=8.554 corridor=0.717 room=1.474
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.116 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.136 m), carries it into the room (half side 0.737 m >= 0.625 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.668 m past it), where a bar at its start yaw (along x, 1.035 m long) overlaps the walls of the 0.717 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 193042 nodes expanded)
name: piano_test2_031
bounds: [-3.327, -2.771, 0.887, 0.887]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-2.867, -0.000]
object: {name: bar, shape: {box: [1.035, 0.121, 0.100]}, start: [-1.950, -0.278], mass: 0.3}
goal: {center: [0.000, -1.555], size: [0.697, 0.300]}
obstacles:
  - {shape: {box: [2.540, 0.100, 0.300]}, pose: [-2.007, 0.409]}
  - {shape: {box: [2.540, 0.100, 0.300]}, pose: [-2.007, -0.409]}
  - {shape: {box: [0.100, 0.717, 0.300]}, pose: [-3.227, -0.000]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [-0.787, 0.598]}
  - {shape: {box: [0.100, 0.479, 0.300]}, pose: [-0.787, -0.598]}
  - {shape: {box: [1.674, 0.100, 0.300]}, pose: [0.000, 0.787]}
  - {shape: {box: [0.100, 1.674, 0.300]}, pose: [0.787, -0.000]}
  - {shape: {box: [0.479, 0.100, 0.300]}, pose: [-0.598, -0.787]}
  - {shape: {box: [0.479, 0.100, 0.300]}, pose: [0.598, -0.787]}
  - {shape: {box: [0.100, 1.884, 0.300]}, pose: [-0.409, -1.679]}
  - {shape: {box: [0.100, 1.884, 0.300]}, pose: [0.409, -1.679]}
  - {shape: {box: [0.917, 0.100, 0.300]}, pose: [0.000, -2.671]}
