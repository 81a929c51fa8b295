# sofa_test_038: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000039: agent_radius=0.130 box=0.528x0.210 doorway=0.300 wall=0.198 yaw=1.336 rooms=1.360+1.428x1.360
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.504 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.662 m) puts it wholly past the wall
name: sofa_test_038_2dof
bounds: [-1.510, -0.830, 1.776, 0.830]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.631, -0.209]
object: {name: bar, shape: {box: [0.528, 0.210, 0.100]}, start: [-0.680, 0.333, 1.336], mass: 0.3}
goal: {center: [0.812, -0.352], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.186, 0.100, 0.300]}, pose: [0.133, -0.730]}
  - {shape: {box: [3.186, 0.100, 0.300]}, pose: [0.133, 0.730]}
  - {shape: {box: [0.100, 1.360, 0.300]}, pose: [-1.410, 0.000]}
  - {shape: {box: [0.100, 1.360, 0.300]}, pose: [1.676, 0.000]}
  - {shape: {box: [0.198, 0.178, 0.300]}, pose: [0.099, -0.591]}
  - {shape: {box: [0.198, 0.882, 0.300]}, pose: [0.099, 0.239]}
