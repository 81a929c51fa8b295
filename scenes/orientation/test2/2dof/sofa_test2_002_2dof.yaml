# sofa_test2_002: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000002: agent_radius=0.150 box=0.600x0.343 doorway=0.406 wall=0.236 yaw=1.461 rooms=1.654+1.500x1.654
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.406 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.736 m) puts it wholly past the wall
name: sofa_test2_002_2dof
bounds: [-1.804, -0.977, 1.886, 0.977]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.395, 0.465]
object: {name: bar, shape: {box: [0.600, 0.343, 0.100]}, start: [-0.827, -0.090, 1.461], mass: 0.3}
goal: {center: [0.886, -0.286], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.590, 0.100, 0.300]}, pose: [0.041, -0.877]}
  - {shape: {box: [3.590, 0.100, 0.300]}, pose: [0.041, 0.877]}
  - {shape: {box: [0.100, 1.654, 0.300]}, pose: [-1.704, 0.000]}
  - {shape: {box: [0.100, 1.654, 0.300]}, pose: [1.786, 0.000]}
  - {shape: {box: [0.236, 0.338, 0.300]}, pose: [0.118, -0.658]}
  - {shape: {box: [0.236, 0.910, 0.300]}, pose: [0.118, 0.372]}
