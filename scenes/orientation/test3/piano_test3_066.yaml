# piano_test3_066: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000073: agent_radius=0.240 kind=room bar=1.196x0.147 aspect=8.136 corridor=0.770 room=1.622
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.123 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.143 m), carries it into the room (half side 0.811 m >= 0.712 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.748 m past it), where a bar at its start yaw (along x, 1.196 m long) overlaps the walls of the 0.770 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 220708 nodes expanded)
name: piano_test3_066
bounds: [-0.961, -2.838, 3.424, 0.961]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [2.954, -0.000]
object: {name: bar, shape: {box: [1.196, 0.147, 0.100]}, start: [1.946, 0.292], mass: 0.3}
goal: {center: [-0.000, -1.709], size: [0.750, 0.300]}
obstacles:
  - {shape: {box: [2.563, 0.100, 0.300]}, pose: [2.093, 0.435]}
  - {shape: {box: [2.563, 0.100, 0.300]}, pose: [2.093, -0.435]}
  - {shape: {box: [0.100, 0.770, 0.300]}, pose: [3.324, -0.000]}
  - {shape: {box: [0.100, 0.526, 0.300]}, pose: [0.861, 0.648]}
  - {shape: {box: [0.100, 0.526, 0.300]}, pose: [0.861, -0.648]}
  - {shape: {box: [1.822, 0.100, 0.300]}, pose: [-0.000, 0.861]}
  - {shape: {box: [0.100, 1.822, 0.300]}, pose: [-0.861, -0.000]}
  - {shape: {box: [0.526, 0.100, 0.300]}, pose: [0.648, -0.861]}
  - {shape: {box: [0.526, 0.100, 0.300]}, pose: [-0.648, -0.861]}
  - {shape: {box: [0.100, 1.877, 0.300]}, pose: [0.435, -1.750]}
  - {shape: {box: [0.100, 1.877, 0.300]}, pose: [-0.435, -1.750]}
  - {shape: {box: [0.970, 0.100, 0.300]}, pose: [-0.000, -2.738]}
