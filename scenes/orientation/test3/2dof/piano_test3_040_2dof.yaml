# piano_test3_040: orientation test3 problem of `regrasp scenes --family piano --set test3`. The 2-DoF twin.
# piano seed 3000044: agent_radius=0.100 kind=room bar=1.146x0.144 aspect=7.958 corridor=0.433 room=1.438
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.723 m past it), where a bar at its start yaw (along x, 1.146 m long) overlaps the walls of the 0.433 m leg: no placement unturned is in the goal
name: piano_test3_040_2dof
bounds: [-0.869, -2.744, 2.854, 0.869]
robot: robots/disc_agent_r100.urdf
agent_start: [2.524, -0.000]
object: {name: bar, shape: {box: [1.146, 0.144, 0.100]}, start: [1.681, 0.125], mass: 0.3}
goal: {center: [-0.000, -1.592], size: [0.413, 0.300]}
obstacles:
  - {shape: {box: [2.085, 0.100, 0.300]}, pose: [1.762, 0.267]}
  - {shape: {box: [2.085, 0.100, 0.300]}, pose: [1.762, -0.267]}
  - {shape: {box: [0.100, 0.433, 0.300]}, pose: [2.754, -0.000]}
  - {shape: {box: [0.100, 0.602, 0.300]}, pose: [0.769, 0.518]}
  - {shape: {box: [0.100, 0.602, 0.300]}, pose: [0.769, -0.518]}
  - {shape: {box: [1.638, 0.100, 0.300]}, pose: [-0.000, 0.769]}
  - {shape: {box: [0.100, 1.638, 0.300]}, pose: [-0.769, -0.000]}
  - {shape: {box: [0.602, 0.100, 0.300]}, pose: [0.518, -0.769]}
  - {shape: {box: [0.602, 0.100, 0.300]}, pose: [-0.518, -0.769]}
  - {shape: {box: [0.100, 1.875, 0.300]}, pose: [0.267, -1.656]}
  - {shape: {box: [0.100, 1.875, 0.300]}, pose: [-0.267, -1.656]}
  - {shape: {box: [0.633, 0.100, 0.300]}, pose: [-0.000, -2.644]}
