# piano_test2_017: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000021: agent_radius=0.110 kind=room bar=0.703x0.109 aspect=6.450 corridor=0.420 room=0.974
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.502 m past it), where a bar at its start yaw (along x, 0.703 m long) overlaps the walls of the 0.420 m leg: no placement unturned is in the goal
name: piano_test2_017_2dof
bounds: [-0.637, -0.637, 2.509, 2.023]
robot: robots/disc_agent_r110.urdf
agent_start: [2.169, 0.000]
object: {name: bar, shape: {box: [0.703, 0.109, 0.100]}, start: [1.537, 0.136], mass: 0.3}
goal: {center: [-0.000, 1.139], size: [0.400, 0.300]}
obstacles:
  - {shape: {box: [1.972, 0.100, 0.300]}, pose: [1.473, -0.260]}
  - {shape: {box: [1.972, 0.100, 0.300]}, pose: [1.473, 0.260]}
  - {shape: {box: [0.100, 0.420, 0.300]}, pose: [2.409, 0.000]}
  - {shape: {box: [0.100, 0.377, 0.300]}, pose: [0.537, -0.398]}
  - {shape: {box: [0.100, 0.377, 0.300]}, pose: [0.537, 0.398]}
  - {shape: {box: [1.174, 0.100, 0.300]}, pose: [-0.000, -0.537]}
  - {shape: {box: [0.100, 1.174, 0.300]}, pose: [-0.537, 0.000]}
  - {shape: {box: [0.377, 0.100, 0.300]}, pose: [0.398, 0.537]}
  - {shape: {box: [0.377, 0.100, 0.300]}, pose: [-0.398, 0.537]}
  - {shape: {box: [0.100, 1.386, 0.300]}, pose: [0.260, 1.180]}
  - {shape: {box: [0.100, 1.386, 0.300]}, pose: [-0.260, 1.180]}
  - {shape: {box: [0.620, 0.100, 0.300]}, pose: [-0.000, 1.923]}
