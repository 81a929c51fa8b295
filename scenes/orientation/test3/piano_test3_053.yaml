# piano_test3_053: orientation test3 problem of `regrasp scenes --family piano --set test3`.
# piano seed 3000058: agent_radius=0.110 kind=room bar=0.991x0.159 aspect=6.233 corridor=0.495 room=1.368
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.096 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.116 m), carries it into the room (half side 0.684 m >= 0.564 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.646 m past it), where a bar at its start yaw (along x, 0.991 m long) overlaps the walls of the 0.495 m leg: no placement unturned is in the goal
# reference: a way with grasp side- middle, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 150085 nodes expanded)
name: piano_test3_053
bounds: [-3.005, -2.605, 0.834, 0.834]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.665, -0.000]
object: {name: bar, shape: {box: [0.991, 0.159, 0.100]}, start: [-1.889, 0.148], mass: 0.3}
goal: {center: [0.000, -1.480], size: [0.475, 0.300]}
obstacles:
  - {shape: {box: [2.271, 0.100, 0.300]}, pose: [-1.820, 0.298]}
  - {shape: {box: [2.271, 0.100, 0.300]}, pose: [-1.820, -0.298]}
  - {shape: {box: [0.100, 0.495, 0.300]}, pose: [-2.905, -0.000]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [-0.734, 0.516]}
  - {shape: {box: [0.100, 0.537, 0.300]}, pose: [-0.734, -0.516]}
  - {shape: {box: [1.568, 0.100, 0.300]}, pose: [0.000, 0.734]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [0.734, -0.000]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [-0.516, -0.734]}
  - {shape: {box: [0.537, 0.100, 0.300]}, pose: [0.516, -0.734]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [-0.298, -1.570]}
  - {shape: {box: [0.100, 1.771, 0.300]}, pose: [0.298, -1.570]}
  - {shape: {box: [0.695, 0.100, 0.300]}, pose: [0.000, -2.505]}
