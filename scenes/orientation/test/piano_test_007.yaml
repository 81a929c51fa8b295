# piano_test_007: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000008: agent_radius=0.140 kind=room bar=0.698x0.160 aspect=4.362 corridor=0.557 room=1.160
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.097 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.117 m), carries it into the room (half side 0.580 m >= 0.460 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.499 m past it), where a bar at its start yaw (along x, 0.698 m long) overlaps the walls of the 0.557 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 130231 nodes expanded)
name: piano_test_007
bounds: [-2.460, -0.730, 0.730, 2.057]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-2.090, 0.000]
object: {name: bar, shape: {box: [0.698, 0.160, 0.100]}, start: [-1.431, 0.179], mass: 0.3}
goal: {center: [0.000, 1.229], size: [0.537, 0.300]}
obstacles:
  - {shape: {box: [1.830, 0.100, 0.300]}, pose: [-1.495, -0.329]}
  - {shape: {box: [1.830, 0.100, 0.300]}, pose: [-1.495, 0.329]}
  - {shape: {box: [0.100, 0.557, 0.300]}, pose: [-2.360, 0.000]}
  - {shape: {box: [0.100, 0.401, 0.300]}, pose: [-0.630, -0.479]}
  - {shape: {box: [0.100, 0.401, 0.300]}, pose: [-0.630, 0.479]}
  - {shape: {box: [1.360, 0.100, 0.300]}, pose: [0.000, -0.630]}
  - {shape: {box: [0.100, 1.360, 0.300]}, pose: [0.630, 0.000]}
  - {shape: {box: [0.401, 0.100, 0.300]}, pose: [-0.479, 0.630]}
  - {shape: {box: [0.401, 0.100, 0.300]}, pose: [0.479, 0.630]}
  - {shape: {box: [0.100, 1.327, 0.300]}, pose: [-0.329, 1.244]}
  - {shape: {box: [0.100, 1.327, 0.300]}, pose: [0.329, 1.244]}
  - {shape: {box: [0.757, 0.100, 0.300]}, pose: [0.000, 1.957]}
