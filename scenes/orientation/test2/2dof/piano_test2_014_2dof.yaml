# piano_test2_014: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000018: agent_radius=0.240 kind=bend bar=1.127x0.251 aspect=4.490 corridor=0.888 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.714 m past it), where a bar at its start yaw (along x, 1.127 m long) overlaps the walls of the 0.888 m leg: no placement unturned is in the goal
name: piano_test2_014_2dof
bounds: [-3.153, -0.594, 0.594, 2.550]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.683, 0.000]
object: {name: bar, shape: {box: [1.127, 0.251, 0.100]}, start: [-1.710, 0.299], mass: 0.3}
goal: {center: [0.000, 1.308], size: [0.868, 0.300]}
obstacles:
  - {shape: {box: [2.659, 0.100, 0.300]}, pose: [-1.774, -0.494]}
  - {shape: {box: [2.659, 0.100, 0.300]}, pose: [-1.774, 0.494]}
  - {shape: {box: [0.100, 0.888, 0.300]}, pose: [-3.053, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.494, -0.494]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.494, 0.494]}
  - {shape: {box: [1.088, 0.100, 0.300]}, pose: [0.000, -0.494]}
  - {shape: {box: [0.100, 1.088, 0.300]}, pose: [0.494, 0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.494, 0.494]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.494, 0.494]}
  - {shape: {box: [0.100, 1.956, 0.300]}, pose: [-0.494, 1.422]}
  - {shape: {box: [0.100, 1.956, 0.300]}, pose: [0.494, 1.422]}
  - {shape: {box: [1.088, 0.100, 0.300]}, pose: [0.000, 2.450]}
