# piano_test2_049: orientation test2 problem of `regrasp scenes --family piano --set test2`.
# piano seed 2000055: agent_radius=0.190 kind=room bar=0.944x0.131 aspect=7.206 corridor=0.598 room=1.280
# feasible by construction: the agent (r) walks past the bar on its free side (2r + 0.067 m), holds it by the middle of that side (agent and bar 2r + t across, the corridor 2r + t + 0.087 m), carries it into the room (half side 0.640 m >= 0.571 m, the reach of agent and bar about the agent's centre), turns 90 deg there and carries it up the other leg into the goal
# needs a turn: the goal's centre band lies above the corner (y >= 0.622 m past it), where a bar at its start yaw (along x, 0.944 m long) overlaps the walls of the 0.598 m leg: no placement unturned is in the goal
# reference: a way with grasp side+ middle, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 125335 nodes expanded)
name: piano_test2_049
bounds: [-0.790, -0.790, 2.661, 2.722]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [2.241, 0.000]
object: {name: bar, shape: {box: [0.944, 0.131, 0.100]}, start: [1.409, -0.214], mass: 0.3}
goal: {center: [-0.000, 1.412], size: [0.578, 0.300]}
obstacles:
  - {shape: {box: [1.971, 0.100, 0.300]}, pose: [1.626, -0.349]}
  - {shape: {box: [1.971, 0.100, 0.300]}, pose: [1.626, 0.349]}
  - {shape: {box: [0.100, 0.598, 0.300]}, pose: [2.561, 0.000]}
  - {shape: {box: [0.100, 0.441, 0.300]}, pose: [0.690, -0.520]}
  - {shape: {box: [0.100, 0.441, 0.300]}, pose: [0.690, 0.520]}
  - {shape: {box: [1.480, 0.100, 0.300]}, pose: [-0.000, -0.690]}
  - {shape: {box: [0.100, 1.480, 0.300]}, pose: [-0.690, 0.000]}
  - {shape: {box: [0.441, 0.100, 0.300]}, pose: [0.520, 0.690]}
  - {shape: {box: [0.441, 0.100, 0.300]}, pose: [-0.520, 0.690]}
  - {shape: {box: [0.100, 1.932, 0.300]}, pose: [0.349, 1.606]}
  - {shape: {box: [0.100, 1.932, 0.300]}, pose: [-0.349, 1.606]}
  - {shape: {box: [0.798, 0.100, 0.300]}, pose: [-0.000, 2.622]}
