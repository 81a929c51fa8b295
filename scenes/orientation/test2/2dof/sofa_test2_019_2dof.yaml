# sofa_test2_019: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000020: agent_radius=0.220 box=0.580x0.212 doorway=0.480 wall=0.104 yaw=1.315 rooms=1.540+1.480x1.540
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.594 m) puts it wholly past the wall
name: sofa_test2_019_2dof
bounds: [-1.734, -0.920, 1.690, 0.920]
robot: robots/disc_agent_r220.urdf
agent_start: [1.267, -0.222]
object: {name: bar, shape: {box: [0.580, 0.212, 0.100]}, start: [0.770, 0.401, -1.315], mass: 0.3}
goal: {center: [-0.744, 0.364], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.324, 0.100, 0.300]}, pose: [-0.022, -0.820]}
  - {shape: {box: [3.324, 0.100, 0.300]}, pose: [-0.022, 0.820]}
  - {shape: {box: [0.100, 1.540, 0.300]}, pose: [1.590, 0.000]}
  - {shape: {box: [0.100, 1.540, 0.300]}, pose: [-1.634, 0.000]}
  - {shape: {box: [0.104, 0.894, 0.300]}, pose: [-0.052, -0.323]}
  - {shape: {box: [0.104, 0.166, 0.300]}, pose: [-0.052, 0.687]}
