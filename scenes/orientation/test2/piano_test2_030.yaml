# piano_test2_030: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000034: agent_radius=0.250 kind=room bar=1.089x0.171 aspect=6.368 corridor=0.808 room=1.504
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.117 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.137 m), carries it into the room (half side 0.752 m >= 0.688 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.695 m past it), where a bar at its start yaw (along x, 1.089 m long) overlaps the walls of the 0.808 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 184898 nodes expanded)
name: piano_test2_030
bounds: [-3.407, -2.674, 0.902, 0.902]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-2.927, -0.000]
object: {name: bar, shape: {box: [1.089, 0.171, 0.100]}, start: [-1.962, 0.299], mass: 0.3}
goal: {center: [0.000, -1.597], size: [0.788, 0.300]}
obstacles:
  - {shape: {box: [2.605, 0.100, 0.300]}, pose: [-2.055, 0.454]}
  - {shape: {box: [2.605, 0.100, 0.300]}, pose: [-2.055, -0.454]}
  - {shape: {box: [0.100, 0.808, 0.300]}, pose: [-3.307, -0.000]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.802, 0.628]}
  - {shape: {box: [0.100, 0.448, 0.300]}, pose: [-0.802, -0.628]}
  - {shape: {box: [1.704, 0.100, 0.300]}, pose: [0.000, 0.802]}
  - {shape: {box: [0.100, 1.704, 0.300]}, pose: [0.802, -0.000]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [-0.628, -0.802]}
  - {shape: {box: [0.448, 0.100, 0.300]}, pose: [0.628, -0.802]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [-0.454, -1.638]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [0.454, -1.638]}
  - {shape: {box: [1.008, 0.100, 0.300]}, pose: [0.000, -2.574]}
