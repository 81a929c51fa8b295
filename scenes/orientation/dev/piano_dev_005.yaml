# piano_dev_005: orientation dev problem of `regrasp scenes --family piano --set dev`.
# piano seed 5: agent_radius=0.180 kind=room bar=0.970x0.202 aspect=4.802 corridor=0.663 room=1.338
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.081 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.101 m), carries it into the room (half side 0.669 m >= 0.617 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.635 m past it), where a bar at its start yaw (along x, 0.970 m long) overlaps the walls of the 0.663 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 131979 nodes expanded)
name: piano_dev_005
bounds: [-0.819, -0.819, 2.685, 2.403]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [2.275, 0.000]
object: {name: bar, shape: {box: [0.970, 0.202, 0.100]}, start: [1.440, -0.211], mass: 0.3}
goal: {center: [-0.000, 1.454], size: [0.643, 0.300]}
obstacles:
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [1.652, -0.382]}
  - {shape: {box: [1.966, 0.100, 0.300]}, pose: [1.652, 0.382]}
  - {shape: {box: [0.100, 0.663, 0.300]}, pose: [2.585, 0.000]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.719, -0.550]}
  - {shape: {box: [0.100, 0.438, 0.300]}, pose: [0.719, 0.550]}
  - {shape: {box: [1.538, 0.100, 0.300]}, pose: [-0.000, -0.719]}
  - {shape: {box: [0.100, 1.538, 0.300]}, pose: [-0.719, 0.000]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [0.550, 0.719]}
  - {shape: {box: [0.438, 0.100, 0.300]}, pose: [-0.550, 0.719]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [0.382, 1.461]}
  - {shape: {box: [0.100, 1.584, 0.300]}, pose: [-0.382, 1.461]}
  - {shape: {box: [0.863, 0.100, 0.300]}, pose: [-0.000, 2.303]}
