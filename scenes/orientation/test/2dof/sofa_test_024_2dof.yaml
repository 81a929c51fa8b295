# sofa_test_024: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000025: agent_radius=0.130 box=0.523x0.253 doorway=0.330 wall=0.124 yaw=1.398 rooms=1.428+1.423x1.428
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.499 m along y, more than the 0.330 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.586 m) puts it wholly past the wall
name: sofa_test_024_2dof
bounds: [-1.578, -0.864, 1.697, 0.864]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.715, -0.219]
object: {name: bar, shape: {box: [0.523, 0.253, 0.100]}, start: [-0.714, 0.264, -1.398], mass: 0.3}
goal: {center: [0.736, 0.133], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.175, 0.100, 0.300]}, pose: [0.060, 0.764]}
  - {shape: {box: [3.175, 0.100, 0.300]}, pose: [0.060, -0.764]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [-1.478, -0.000]}
  - {shape: {box: [0.100, 1.428, 0.300]}, pose: [1.597, -0.000]}
  - {shape: {box: [0.124, 0.416, 0.300]}, pose: [0.062, 0.506]}
  - {shape: {box: [0.124, 0.682, 0.300]}, pose: [0.062, -0.373]}
