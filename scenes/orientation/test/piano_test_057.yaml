# piano_test_057: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000064: agent_radius=0.250 kind=room bar=1.039x0.158 aspect=6.576 corridor=0.783 room=1.570
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.105 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.125 m), carries it into the room (half side 0.785 m >= 0.661 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.670 m past it), where a bar at its start yaw (along x, 1.039 m long) overlaps the walls of the 0.783 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 229005 nodes expanded)
name: piano_test_057
bounds: [-0.935, -0.935, 3.057, 2.941]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [2.577, 0.000]
object: {name: bar, shape: {box: [1.039, 0.158, 0.100]}, start: [1.638, -0.293], mass: 0.3}
goal: {center: [-0.000, 1.605], size: [0.763, 0.300]}
obstacles:
  - {shape: {box: [2.222, 0.100, 0.300]}, pose: [1.896, -0.442]}
  - {shape: {box: [2.222, 0.100, 0.300]}, pose: [1.896, 0.442]}
  - {shape: {box: [0.100, 0.783, 0.300]}, pose: [2.957, 0.000]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [0.835, -0.638]}
  - {shape: {box: [0.100, 0.494, 0.300]}, pose: [0.835, 0.638]}
  - {shape: {box: [1.770, 0.100, 0.300]}, pose: [-0.000, -0.835]}
  - {shape: {box: [0.100, 1.770, 0.300]}, pose: [-0.835, 0.000]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [0.638, 0.835]}
  - {shape: {box: [0.494, 0.100, 0.300]}, pose: [-0.638, 0.835]}
  - {shape: {box: [0.100, 2.006, 0.300]}, pose: [0.442, 1.788]}
  - {shape: {box: [0.100, 2.006, 0.300]}, pose: [-0.442, 1.788]}
  - {shape: {box: [0.983, 0.100, 0.300]}, pose: [-0.000, 2.841]}
