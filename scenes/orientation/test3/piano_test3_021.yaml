# piano_test3_021: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000024: agent_radius=0.200 kind=room bar=1.016x0.129 aspect=7.876 corridor=0.648 room=1.324
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.099 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.119 m), carries it into the room (half side 0.662 m >= 0.605 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.658 m past it), where a bar at its start yaw (along x, 1.016 m long) overlaps the walls of the 0.648 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 129639 nodes expanded)
name: piano_test3_021
bounds: [-0.812, -0.812, 2.779, 2.704]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [2.349, 0.000]
object: {name: bar, shape: {box: [1.016, 0.129, 0.100]}, start: [1.471, 0.240], mass: 0.3}
goal: {center: [-0.000, 1.470], size: [0.628, 0.300]}
obstacles:
  - {shape: {box: [2.067, 0.100, 0.300]}, pose: [1.696, -0.374]}
  - {shape: {box: [2.067, 0.100, 0.300]}, pose: [1.696, 0.374]}
  - {shape: {box: [0.100, 0.648, 0.300]}, pose: [2.679, 0.000]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.712, -0.543]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.712, 0.543]}
  - {shape: {box: [1.524, 0.100, 0.300]}, pose: [-0.000, -0.712]}
  - {shape: {box: [0.100, 1.524, 0.300]}, pose: [-0.712, 0.000]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [0.543, 0.712]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [-0.543, 0.712]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [0.374, 1.608]}
  - {shape: {box: [0.100, 1.892, 0.300]}, pose: [-0.374, 1.608]}
  - {shape: {box: [0.848, 0.100, 0.300]}, pose: [-0.000, 2.604]}
