# piano_test3_041: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000045: agent_radius=0.230 kind=room bar=0.943x0.102 aspect=9.245 corridor=0.682 room=1.278
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.100 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.120 m), carries it into the room (half side 0.639 m >= 0.577 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.622 m past it), where a bar at its start yaw (along x, 0.943 m long) overlaps the walls of the 0.682 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 132547 nodes expanded)
name: piano_test3_041
bounds: [-0.789, -2.563, 2.955, 0.789]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.495, -0.000]
object: {name: bar, shape: {box: [0.943, 0.102, 0.100]}, start: [1.623, 0.270], mass: 0.3}
goal: {center: [-0.000, -1.411], size: [0.662, 0.300]}
obstacles:
  - {shape: {box: [2.266, 0.100, 0.300]}, pose: [1.772, 0.391]}
  - {shape: {box: [2.266, 0.100, 0.300]}, pose: [1.772, -0.391]}
  - {shape: {box: [0.100, 0.682, 0.300]}, pose: [2.855, -0.000]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [0.689, 0.540]}
  - {shape: {box: [0.100, 0.398, 0.300]}, pose: [0.689, -0.540]}
  - {shape: {box: [1.478, 0.100, 0.300]}, pose: [-0.000, 0.689]}
  - {shape: {box: [0.100, 1.478, 0.300]}, pose: [-0.689, -0.000]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [0.540, -0.689]}
  - {shape: {box: [0.398, 0.100, 0.300]}, pose: [-0.540, -0.689]}
  - {shape: {box: [0.100, 1.774, 0.300]}, pose: [0.391, -1.526]}
  - {shape: {box: [0.100, 1.774, 0.300]}, pose: [-0.391, -1.526]}
  - {shape: {box: [0.882, 0.100, 0.300]}, pose: [-0.000, -2.463]}
