# sofa_test_042: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000043: agent_radius=0.230 box=0.600x0.215 doorway=0.500 wall=0.232 yaw=1.575 rooms=1.574+1.500x1.574
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.732 m) puts it wholly past the wall
name: sofa_test_042_2dof
bounds: [-1.882, -0.937, 1.724, 0.937]
robot: robots/disc_agent_r230.urdf
agent_start: [1.070, -0.447]
object: {name: bar, shape: {box: [0.600, 0.215, 0.100]}, start: [0.787, 0.209, 1.575], mass: 0.3}
goal: {center: [-0.882, -0.219], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.506, 0.100, 0.300]}, pose: [-0.079, 0.837]}
  - {shape: {box: [3.506, 0.100, 0.300]}, pose: [-0.079, -0.837]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [1.624, -0.000]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [-1.782, -0.000]}
  - {shape: {box: [0.232, 0.756, 0.300]}, pose: [-0.116, 0.409]}
  - {shape: {box: [0.232, 0.318, 0.300]}, pose: [-0.116, -0.628]}
