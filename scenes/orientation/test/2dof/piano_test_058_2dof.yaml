# piano_test_058: orientation test problem of `regrasp scenes --family piano --set test`. The 2-DoF twin.
# piano seed 1000065: agent_radius=0.250 kind=bend bar=1.073x0.158 aspect=6.791 corridor=0.782 bend
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): the goal's centre band lies above the corner (y >= 0.687 m past it), where a bar at its start yaw (along x, 1.073 m long) overlaps the walls of the 0.782 m leg: no placement unturned is in the goal
name: piano_test_058_2dof
bounds: [-2.997, -2.485, 0.541, 0.541]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.517, -0.000]
object: {name: bar, shape: {box: [1.073, 0.158, 0.100]}, start: [-1.561, 0.292], mass: 0.3}
goal: {center: [0.000, -1.228], size: [0.762, 0.300]}
obstacles:
  - {shape: {box: [2.556, 0.100, 0.300]}, pose: [-1.669, 0.441]}
  - {shape: {box: [2.556, 0.100, 0.300]}, pose: [-1.669, -0.441]}
  - {shape: {box: [0.100, 0.782, 0.300]}, pose: [-2.897, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.441, 0.441]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.441, -0.441]}
  - {shape: {box: [0.982, 0.100, 0.300]}, pose: [0.000, 0.441]}
  - {shape: {box: [0.100, 0.982, 0.300]}, pose: [0.441, -0.000]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [-0.441, -0.441]}
  - {shape: {box: [0.100, 0.100, 0.300]}, pose: [0.441, -0.441]}
  - {shape: {box: [0.100, 1.944, 0.300]}, pose: [-0.441, -1.363]}
  - {shape: {box: [0.100, 1.944, 0.300]}, pose: [0.441, -1.363]}
  - {shape: {box: [0.982, 0.100, 0.300]}, pose: [0.000, -2.385]}
