# piano_test_065: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000072: agent_radius=0.240 kind=room bar=0.993x0.153 aspect=6.490 corridor=0.783 room=1.372
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.130 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.150 m), carries it into the room (half side 0.686 m >= 0.633 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.647 m past it), where a bar at its start yaw (along x, 0.993 m long) overlaps the walls of the 0.783 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 151306 nodes expanded)
name: piano_test_065
bounds: [-2.902, -2.486, 0.836, 0.836]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-2.432, -0.000]
object: {name: bar, shape: {box: [0.993, 0.153, 0.100]}, start: [-1.525, -0.295], mass: 0.3}
goal: {center: [0.000, -1.483], size: [0.763, 0.300]}
obstacles:
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.769, 0.442]}
  - {shape: {box: [2.166, 0.100, 0.300]}, pose: [-1.769, -0.442]}
  - {shape: {box: [0.100, 0.783, 0.300]}, pose: [-2.802, -0.000]}
  - {shape: {box: [0.100, 0.395, 0.300]}, pose: [-0.736, 0.589]}
  - {shape: {box: [0.100, 0.395, 0.300]}, pose: [-0.736, -0.589]}
  - {shape: {box: [1.572, 0.100, 0.300]}, pose: [0.000, 0.736]}
  - {shape: {box: [0.100, 1.572, 0.300]}, pose: [0.736, -0.000]}
  - {shape: {box: [0.395, 0.100, 0.300]}, pose: [-0.589, -0.736]}
  - {shape: {box: [0.395, 0.100, 0.300]}, pose: [0.589, -0.736]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [-0.442, -1.511]}
  - {shape: {box: [0.100, 1.650, 0.300]}, pose: [0.442, -1.511]}
  - {shape: {box: [0.983, 0.100, 0.300]}, pose: [0.000, -2.386]}
