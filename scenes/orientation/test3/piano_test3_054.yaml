# piano_test3_054: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000059: agent_radius=0.180 kind=room bar=1.121x0.114 aspect=9.833 corridor=0.628 room=1.412
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.134 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.154 m), carries it into the room (half side 0.706 m >= 0.633 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.711 m past it), where a bar at its start yaw (along x, 1.121 m long) overlaps the walls of the 0.628 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 155965 nodes expanded)
name: piano_test3_054
bounds: [-0.856, -0.856, 2.882, 2.971]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.472, 0.000]
object: {name: bar, shape: {box: [1.121, 0.114, 0.100]}, start: [1.562, -0.237], mass: 0.3}
goal: {center: [-0.000, 1.567], size: [0.608, 0.300]}
obstacles:
  - {shape: {box: [2.126, 0.100, 0.300]}, pose: [1.769, -0.364]}
  - {shape: {box: [2.126, 0.100, 0.300]}, pose: [1.769, 0.364]}
  - {shape: {box: [0.100, 0.628, 0.300]}, pose: [2.782, 0.000]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.756, -0.560]}
  - {shape: {box: [0.100, 0.492, 0.300]}, pose: [0.756, 0.560]}
  - {shape: {box: [1.612, 0.100, 0.300]}, pose: [-0.000, -0.756]}
  - {shape: {box: [0.100, 1.612, 0.300]}, pose: [-0.756, 0.000]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [0.560, 0.756]}
  - {shape: {box: [0.492, 0.100, 0.300]}, pose: [-0.560, 0.756]}
  - {shape: {box: [0.100, 2.115, 0.300]}, pose: [0.364, 1.764]}
  - {shape: {box: [0.100, 2.115, 0.300]}, pose: [-0.364, 1.764]}
  - {shape: {box: [0.828, 0.100, 0.300]}, pose: [-0.000, 2.871]}
