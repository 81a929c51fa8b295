# piano_test_051: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000057: agent_radius=0.150 kind=room bar=1.118x0.151 aspect=7.404 corridor=0.556 room=1.534
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.085 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.105 m), carries it into the room (half side 0.767 m >= 0.635 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.709 m past it), where a bar at its start yaw (along x, 1.118 m long) overlaps the walls of the 0.556 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 191476 nodes expanded)
name: piano_test_051
bounds: [-0.917, -2.878, 3.316, 0.917]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [2.936, -0.000]
object: {name: bar, shape: {box: [1.118, 0.151, 0.100]}, start: [2.057, -0.183], mass: 0.3}
goal: {center: [-0.000, -1.626], size: [0.536, 0.300]}
obstacles:
  - {shape: {box: [2.499, 0.100, 0.300]}, pose: [2.017, 0.328]}
  - {shape: {box: [2.499, 0.100, 0.300]}, pose: [2.017, -0.328]}
  - {shape: {box: [0.100, 0.556, 0.300]}, pose: [3.216, -0.000]}
  - {shape: {box: [0.100, 0.589, 0.300]}, pose: [0.817, 0.573]}
  - {shape: {box: [0.100, 0.589, 0.300]}, pose: [0.817, -0.573]}
  - {shape: {box: [1.734, 0.100, 0.300]}, pose: [-0.000, 0.817]}
  - {shape: {box: [0.100, 1.734, 0.300]}, pose: [-0.817, -0.000]}
  - {shape: {box: [0.589, 0.100, 0.300]}, pose: [0.573, -0.817]}
  - {shape: {box: [0.589, 0.100, 0.300]}, pose: [-0.573, -0.817]}
  - {shape: {box: [0.100, 1.961, 0.300]}, pose: [0.328, -1.748]}
  - {shape: {box: [0.100, 1.961, 0.300]}, pose: [-0.328, -1.748]}
  - {shape: {box: [0.756, 0.100, 0.300]}, pose: [-0.000, -2.778]}
