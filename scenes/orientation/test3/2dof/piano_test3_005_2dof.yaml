# piano_test3_005: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000006: agent_radius=0.120 kind=room bar=0.983x0.156 aspect=6.301 corridor=0.499 room=1.278
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.642 m past it), where a bar at its start yaw (along x, 0.983 m long) overlaps the walls of the 0.499 m leg: no placement unturned is in the goal
name: piano_test3_005_2dof
bounds: [-0.789, -0.789, 2.738, 2.585]
robot: robots/disc_agent_r120.urdf
agent_start: [2.388, 0.000]
object: {name: bar, shape: {box: [0.983, 0.156, 0.100]}, start: [1.606, -0.152], mass: 0.3}
goal: {center: [-0.000, 1.431], size: [0.479, 0.300]}
obstacles:
  - {shape: {box: [2.049, 0.100, 0.300]}, pose: [1.664, -0.300]}
  - {shape: {box: [2.049, 0.100, 0.300]}, pose: [1.664, 0.300]}
  - {shape: {box: [0.100, 0.499, 0.300]}, pose: [2.638, 0.000]}
  - {shape: {box: [0.100, 0.490, 0.300]}, pose: [0.689, -0.494]}
  - {shape: {box: [0.100, 0.490, 0.300]}, pose: [0.689, 0.494]}
  - {shape: {box: [1.478, 0.100, 0.300]}, pose: [-0.000, -0.689]}
  - {shape: {box: [0.100, 1.478, 0.300]}, pose: [-0.689, 0.000]}
  - {shape: {box: [0.490, 0.100, 0.300]}, pose: [0.494, 0.689]}
  - {shape: {box: [0.490, 0.100, 0.300]}, pose: [-0.494, 0.689]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [0.300, 1.537]}
  - {shape: {box: [0.100, 1.796, 0.300]}, pose: [-0.300, 1.537]}
  - {shape: {box: [0.699, 0.100, 0.300]}, pose: [-0.000, 2.485]}
