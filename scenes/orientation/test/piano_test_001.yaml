# piano_test_001: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000001: agent_radius=0.190 kind=room bar=1.040x0.139 aspect=7.482 corridor=0.637 room=1.434
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.098 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.118 m), carries it into the room (half side 0.717 m >= 0.615 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.670 m past it), where a bar at its start yaw (along x, 1.040 m long) overlaps the walls of the 0.637 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 175604 nodes expanded)
name: piano_test_001
bounds: [-3.089, -0.867, 0.867, 2.801]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-2.669, 0.000]
object: {name: bar, shape: {box: [1.040, 0.139, 0.100]}, start: [-1.789, -0.229], mass: 0.3}
goal: {center: [0.000, 1.537], size: [0.617, 0.300]}
obstacles:
  - {shape: {box: [2.322, 0.100, 0.300]}, pose: [-1.878, -0.369]}
  - {shape: {box: [2.322, 0.100, 0.300]}, pose: [-1.878, 0.369]}
  - {shape: {box: [0.100, 0.637, 0.300]}, pose: [-2.989, 0.000]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [-0.767, -0.568]}
  - {shape: {box: [0.100, 0.498, 0.300]}, pose: [-0.767, 0.568]}
  - {shape: {box: [1.634, 0.100, 0.300]}, pose: [0.000, -0.767]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [0.767, 0.000]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [-0.568, 0.767]}
  - {shape: {box: [0.498, 0.100, 0.300]}, pose: [0.568, 0.767]}
  - {shape: {box: [0.100, 1.934, 0.300]}, pose: [-0.369, 1.684]}
  - {shape: {box: [0.100, 1.934, 0.300]}, pose: [0.369, 1.684]}
  - {shape: {box: [0.837, 0.100, 0.300]}, pose: [0.000, 2.701]}
