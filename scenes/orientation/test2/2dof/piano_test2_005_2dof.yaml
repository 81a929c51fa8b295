# piano_test2_005: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000006: agent_radius=0.100 kind=room bar=0.670x0.085 aspect=7.882 corridor=0.416 room=1.026
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.485 m past it), where a bar at its start yaw (along x, 0.670 m long) overlaps the walls of the 0.416 m leg: no placement unturned is in the goal
name: piano_test2_005_2dof
bounds: [-2.174, -0.663, 0.663, 2.327]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.844, 0.000]
object: {name: bar, shape: {box: [0.670, 0.085, 0.100]}, start: [-1.239, 0.146], mass: 0.3}
goal: {center: [0.000, 1.148], size: [0.396, 0.300]}
obstacles:
  - {shape: {box: [1.611, 0.100, 0.300]}, pose: [-1.319, -0.258]}
  - {shape: {box: [1.611, 0.100, 0.300]}, pose: [-1.319, 0.258]}
  - {shape: {box: [0.100, 0.416, 0.300]}, pose: [-2.074, 0.000]}
  - {shape: {box: [0.100, 0.405, 0.300]}, pose: [-0.563, -0.411]}
  - {shape: {box: [0.100, 0.405, 0.300]}, pose: [-0.563, 0.411]}
  - {shape: {box: [1.226, 0.100, 0.300]}, pose: [0.000, -0.563]}
  - {shape: {box: [0.100, 1.226, 0.300]}, pose: [0.563, 0.000]}
  - {shape: {box: [0.405, 0.100, 0.300]}, pose: [-0.411, 0.563]}
  - {shape: {box: [0.405, 0.100, 0.300]}, pose: [0.411, 0.563]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [-0.258, 1.345]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [0.258, 1.345]}
  - {shape: {box: [0.616, 0.100, 0.300]}, pose: [0.000, 2.227]}
