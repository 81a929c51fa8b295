# sofa_test3_039: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000040: agent_radius=0.110 box=0.830x0.308 doorway=0.395 wall=0.202 yaw=1.604 rooms=1.678+1.730x1.678
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.793 m along y, more than the 0.395 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.817 m) puts it wholly past the wall
name: sofa_test3_039_2dof
bounds: [-1.828, -0.989, 2.082, 0.989]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.192, 0.568]
object: {name: bar, shape: {box: [0.830, 0.308, 0.100]}, start: [-0.839, -0.241, 1.604], mass: 0.3}
goal: {center: [0.967, 0.493], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.810, 0.100, 0.300]}, pose: [0.127, -0.889]}
  - {shape: {box: [3.810, 0.100, 0.300]}, pose: [0.127, 0.889]}
  - {shape: {box: [0.100, 1.678, 0.300]}, pose: [-1.728, 0.000]}
  - {shape: {box: [0.100, 1.678, 0.300]}, pose: [1.982, 0.000]}
  - {shape: {box: [0.202, 1.135, 0.300]}, pose: [0.101, -0.272]}
  - {shape: {box: [0.202, 0.148, 0.300]}, pose: [0.101, 0.765]}
