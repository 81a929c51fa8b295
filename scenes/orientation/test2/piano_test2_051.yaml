# piano_test2_051: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000057: agent_radius=0.150 kind=room bar=0.783x0.175 aspect=4.474 corridor=0.628 room=1.260
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.133 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.153 m), carries it into the room (half side 0.630 m >= 0.509 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.542 m past it), where a bar at its start yaw (along x, 0.783 m long) overlaps the walls of the 0.628 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 28 yaw step(s) of 2.5 deg (grid 0.020 m, 163338 nodes expanded)
name: piano_test2_051
bounds: [-0.780, -2.176, 2.654, 0.780]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [2.274, -0.000]
object: {name: bar, shape: {box: [0.783, 0.175, 0.100]}, start: [1.563, 0.207], mass: 0.3}
goal: {center: [-0.000, -1.322], size: [0.608, 0.300]}
obstacles:
  - {shape: {box: [1.974, 0.100, 0.300]}, pose: [1.617, 0.364]}
  - {shape: {box: [1.974, 0.100, 0.300]}, pose: [1.617, -0.364]}
  - {shape: {box: [0.100, 0.628, 0.300]}, pose: [2.554, -0.000]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.680, 0.522]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [0.680, -0.522]}
  - {shape: {box: [1.460, 0.100, 0.300]}, pose: [-0.000, 0.680]}
  - {shape: {box: [0.100, 1.460, 0.300]}, pose: [-0.680, -0.000]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [0.522, -0.680]}
  - {shape: {box: [0.416, 0.100, 0.300]}, pose: [-0.522, -0.680]}
  - {shape: {box: [0.100, 1.396, 0.300]}, pose: [0.364, -1.328]}
  - {shape: {box: [0.100, 1.396, 0.300]}, pose: [-0.364, -1.328]}
  - {shape: {box: [0.828, 0.100, 0.300]}, pose: [-0.000, -2.076]}
