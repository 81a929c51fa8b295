# piano_test_061: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000068: agent_radius=0.220 kind=room bar=0.915x0.130 aspect=7.038 corridor=0.726 room=1.426
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.136 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.156 m), carries it into the room (half side 0.713 m >= 0.576 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.608 m past it), where a bar at its start yaw (along x, 0.915 m long) overlaps the walls of the 0.726 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 210069 nodes expanded)
name: piano_test_061
bounds: [-2.993, -0.863, 0.863, 2.504]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-2.543, 0.000]
object: {name: bar, shape: {box: [0.915, 0.130, 0.100]}, start: [-1.696, -0.278], mass: 0.3}
goal: {center: [0.000, 1.471], size: [0.706, 0.300]}
obstacles:
  - {shape: {box: [2.230, 0.100, 0.300]}, pose: [-1.828, -0.413]}
  - {shape: {box: [2.230, 0.100, 0.300]}, pose: [-1.828, 0.413]}
  - {shape: {box: [0.100, 0.726, 0.300]}, pose: [-2.893, 0.000]}
  - {shape: {box: [0.100, 0.450, 0.300]}, pose: [-0.763, -0.588]}
  - {shape: {box: [0.100, 0.450, 0.300]}, pose: [-0.763, 0.588]}
  - {shape: {box: [1.626, 0.100, 0.300]}, pose: [0.000, -0.763]}
  - {shape: {box: [0.100, 1.626, 0.300]}, pose: [0.763, 0.000]}
  - {shape: {box: [0.450, 0.100, 0.300]}, pose: [-0.588, 0.763]}
  - {shape: {box: [0.450, 0.100, 0.300]}, pose: [0.588, 0.763]}
  - {shape: {box: [0.100, 1.641, 0.300]}, pose: [-0.413, 1.534]}
  - {shape: {box: [0.100, 1.641, 0.300]}, pose: [0.413, 1.534]}
  - {shape: {box: [0.926, 0.100, 0.300]}, pose: [0.000, 2.404]}
