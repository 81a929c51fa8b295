# piano_test2_067: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000075: agent_radius=0.200 kind=room bar=0.906x0.100 aspect=9.060 corridor=0.612 room=1.276
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.092 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.112 m), carries it into the room (half side 0.638 m >= 0.543 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.603 m past it), where a bar at its start yaw (along x, 0.906 m long) overlaps the walls of the 0.612 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 138561 nodes expanded)
name: piano_test2_067
bounds: [-2.778, -0.788, 0.788, 2.467]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.348, 0.000]
object: {name: bar, shape: {box: [0.906, 0.100, 0.100]}, start: [-1.525, 0.236], mass: 0.3}
goal: {center: [0.000, 1.391], size: [0.592, 0.300]}
obstacles:
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [-1.683, -0.356]}
  - {shape: {box: [2.090, 0.100, 0.300]}, pose: [-1.683, 0.356]}
  - {shape: {box: [0.100, 0.612, 0.300]}, pose: [-2.678, 0.000]}
  - {shape: {box: [0.100, 0.432, 0.300]}, pose: [-0.688, -0.522]}
  - {shape: {box: [0.100, 0.432, 0.300]}, pose: [-0.688, 0.522]}
  - {shape: {box: [1.476, 0.100, 0.300]}, pose: [0.000, -0.688]}
  - {shape: {box: [0.100, 1.476, 0.300]}, pose: [0.688, 0.000]}
  - {shape: {box: [0.432, 0.100, 0.300]}, pose: [-0.522, 0.688]}
  - {shape: {box: [0.432, 0.100, 0.300]}, pose: [0.522, 0.688]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [-0.356, 1.478]}
  - {shape: {box: [0.100, 1.679, 0.300]}, pose: [0.356, 1.478]}
  - {shape: {box: [0.812, 0.100, 0.300]}, pose: [0.000, 2.367]}
