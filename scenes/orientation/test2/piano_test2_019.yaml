# piano_test2_019: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000023: agent_radius=0.190 kind=room bar=0.860x0.111 aspect=7.748 corridor=0.643 room=1.326
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.132 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.152 m), carries it into the room (half side 0.663 m >= 0.525 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.580 m past it), where a bar at its start yaw (along x, 0.860 m long) overlaps the walls of the 0.643 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 185847 nodes expanded)
name: piano_test2_019
bounds: [-0.813, -2.541, 2.977, 0.813]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [2.557, -0.000]
object: {name: bar, shape: {box: [0.860, 0.111, 0.100]}, start: [1.767, 0.246], mass: 0.3}
goal: {center: [-0.000, -1.393], size: [0.623, 0.300]}
obstacles:
  - {shape: {box: [2.264, 0.100, 0.300]}, pose: [1.795, 0.372]}
  - {shape: {box: [2.264, 0.100, 0.300]}, pose: [1.795, -0.372]}
  - {shape: {box: [0.100, 0.643, 0.300]}, pose: [2.877, -0.000]}
  - {shape: {box: [0.100, 0.442, 0.300]}, pose: [0.713, 0.542]}
  - {shape: {box: [0.100, 0.442, 0.300]}, pose: [0.713, -0.542]}
  - {shape: {box: [1.526, 0.100, 0.300]}, pose: [-0.000, 0.713]}
  - {shape: {box: [0.100, 1.526, 0.300]}, pose: [-0.713, -0.000]}
  - {shape: {box: [0.442, 0.100, 0.300]}, pose: [0.542, -0.713]}
  - {shape: {box: [0.442, 0.100, 0.300]}, pose: [-0.542, -0.713]}
  - {shape: {box: [0.100, 1.728, 0.300]}, pose: [0.372, -1.527]}
  - {shape: {box: [0.100, 1.728, 0.300]}, pose: [-0.372, -1.527]}
  - {shape: {box: [0.843, 0.100, 0.300]}, pose: [-0.000, -2.441]}
