# piano_test_031: orientation test problem of `regrasp scenes --family piano --set test`.
# piano seed 1000036: agent_radius=0.100 kind=room bar=0.856x0.102 aspect=8.392 corridor=0.416 room=1.082
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.094 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.114 m), carries it into the room (half side 0.541 m >= 0.473 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.578 m past it), where a bar at its start yaw (along x, 0.856 m long) overlaps the walls of the 0.416 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 82358 nodes expanded)
name: piano_test_031
bounds: [-2.493, -0.691, 0.691, 2.287]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-2.163, 0.000]
object: {name: bar, shape: {box: [0.856, 0.102, 0.100]}, start: [-1.465, -0.137], mass: 0.3}
goal: {center: [0.000, 1.269], size: [0.396, 0.300]}
obstacles:
  - {shape: {box: [1.902, 0.100, 0.300]}, pose: [-1.492, -0.258]}
  - {shape: {box: [1.902, 0.100, 0.300]}, pose: [-1.492, 0.258]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [-2.393, 0.000]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [-0.591, -0.425]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [-0.591, 0.425]}
  - {shape: {box: [1.282, 0.100, 0.300]}, pose: [0.000, -0.591]}
  - {shape: {box: [0.100, 1.282, 0.300]}, pose: [0.591, 0.000]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [-0.425, 0.591]}
  - {shape: {box: [0.433, 0.100, 0.300]}, pose: [0.425, 0.591]}
  - {shape: {box: [0.100, 1.596, 0.300]}, pose: [-0.258, 1.339]}
  - {shape: {box: [0.100, 1.596, 0.300]}, pose: [0.258, 1.339]}
  - {shape: {box: [0.616, 0.100, 0.300]}, pose: [0.000, 2.187]}
