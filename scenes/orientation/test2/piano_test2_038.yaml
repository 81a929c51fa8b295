# piano_test2_038: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000042: agent_radius=0.200 kind=room bar=0.844x0.119 aspect=7.092 corridor=0.659 room=1.176
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.120 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.140 m), carries it into the room (half side 0.588 m >= 0.529 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.572 m past it), where a bar at its start yaw (along x, 0.844 m long) overlaps the walls of the 0.659 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 109417 nodes expanded)
name: piano_test2_038
bounds: [-0.738, -0.738, 2.777, 2.531]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [2.347, 0.000]
object: {name: bar, shape: {box: [0.844, 0.119, 0.100]}, start: [1.555, 0.250], mass: 0.3}
goal: {center: [-0.000, 1.310], size: [0.639, 0.300]}
obstacles:
  - {shape: {box: [2.139, 0.100, 0.300]}, pose: [1.658, -0.380]}
  - {shape: {box: [2.139, 0.100, 0.300]}, pose: [1.658, 0.380]}
  - {shape: {box: [0.100, 0.659, 0.300]}, pose: [2.677, 0.000]}
  - {shape: {box: [0.100, 0.358, 0.300]}, pose: [0.638, -0.509]}
  - {shape: {box: [0.100, 0.358, 0.300]}, pose: [0.638, 0.509]}
  - {shape: {box: [1.376, 0.100, 0.300]}, pose: [-0.000, -0.638]}
  - {shape: {box: [0.100, 1.376, 0.300]}, pose: [-0.638, 0.000]}
  - {shape: {box: [0.358, 0.100, 0.300]}, pose: [0.509, 0.638]}
  - {shape: {box: [0.358, 0.100, 0.300]}, pose: [-0.509, 0.638]}
  - {shape: {box: [0.100, 1.793, 0.300]}, pose: [0.380, 1.485]}
  - {shape: {box: [0.100, 1.793, 0.300]}, pose: [-0.380, 1.485]}
  - {shape: {box: [0.859, 0.100, 0.300]}, pose: [-0.000, 2.431]}
