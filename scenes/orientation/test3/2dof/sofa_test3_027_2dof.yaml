# sofa_test3_027: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000028: agent_radius=0.160 box=0.685x0.279 doorway=0.360 wall=0.239 yaw=1.303 rooms=1.614+1.585x1.614
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.654 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.782 m) puts it wholly past the wall
name: sofa_test3_027_2dof
bounds: [-1.764, -0.957, 1.974, 0.957]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.343, 0.450]
object: {name: bar, shape: {box: [0.685, 0.279, 0.100]}, start: [-0.807, -0.296, -1.303], mass: 0.3}
goal: {center: [0.932, 0.040], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.638, 0.100, 0.300]}, pose: [0.105, 0.857]}
  - {shape: {box: [3.638, 0.100, 0.300]}, pose: [0.105, -0.857]}
  - {shape: {box: [0.100, 1.614, 0.300]}, pose: [-1.664, -0.000]}
  - {shape: {box: [0.100, 1.614, 0.300]}, pose: [1.874, -0.000]}
  - {shape: {box: [0.239, 0.587, 0.300]}, pose: [0.120, 0.514]}
  - {shape: {box: [0.239, 0.667, 0.300]}, pose: [0.120, -0.474]}
