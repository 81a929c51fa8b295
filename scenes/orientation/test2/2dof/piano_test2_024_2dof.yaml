# piano_test2_024: orientation test2 problem of `regrasp scenes --family piano --set test2`. The 2-DoF twin.
# piano seed 2000028: agent_radius=0.220 kind=room bar=0.799x0.127 aspect=6.291 corridor=0.683 room=1.222
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.550 m past it), where a bar at its start yaw (along x, 0.799 m long) overlaps the walls of the 0.683 m leg: no placement unturned is in the goal
name: piano_test2_024_2dof
bounds: [-0.761, -0.761, 2.815, 2.342]
robot: robots/disc_agent_r220.urdf
agent_start: [2.365, 0.000]
object: {name: bar, shape: {box: [0.799, 0.127, 0.100]}, start: [1.576, 0.258], mass: 0.3}
goal: {center: [-0.000, 1.311], size: [0.663, 0.300]}
obstacles:
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [1.688, -0.392]}
  - {shape: {box: [2.154, 0.100, 0.300]}, pose: [1.688, 0.392]}
  - {shape: {box: [0.100, 0.683, 0.300]}, pose: [2.715, 0.000]}
  - {shape: {box: [0.100, 0.369, 0.300]}, pose: [0.661, -0.526]}
  - {shape: {box: [0.100, 0.369, 0.300]}, pose: [0.661, 0.526]}
  - {shape: {box: [1.422, 0.100, 0.300]}, pose: [-0.000, -0.661]}
  - {shape: {box: [0.100, 1.422, 0.300]}, pose: [-0.661, 0.000]}
  - {shape: {box: [0.369, 0.100, 0.300]}, pose: [0.526, 0.661]}
  - {shape: {box: [0.369, 0.100, 0.300]}, pose: [-0.526, 0.661]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [0.392, 1.402]}
  - {shape: {box: [0.100, 1.581, 0.300]}, pose: [-0.392, 1.402]}
  - {shape: {box: [0.883, 0.100, 0.300]}, pose: [-0.000, 2.242]}
