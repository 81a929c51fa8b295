# sofa_test3_069: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000070: agent_radius=0.130 box=0.414x0.237 doorway=0.307 wall=0.143 yaw=1.529 rooms=1.342+1.314x1.342
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.395 m along y, more than the 0.307 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.550 m) puts it wholly past the wall
name: sofa_test3_069_2dof
bounds: [-1.492, -0.821, 1.607, 0.821]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.076, 0.388]
object: {name: bar, shape: {box: [0.414, 0.237, 0.100]}, start: [-0.671, -0.170, -1.529], mass: 0.3}
goal: {center: [0.700, -0.294], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.999, 0.100, 0.300]}, pose: [0.057, 0.721]}
  - {shape: {box: [2.999, 0.100, 0.300]}, pose: [0.057, -0.721]}
  - {shape: {box: [0.100, 1.342, 0.300]}, pose: [-1.392, -0.000]}
  - {shape: {box: [0.100, 1.342, 0.300]}, pose: [1.507, -0.000]}
  - {shape: {box: [0.143, 0.812, 0.300]}, pose: [0.072, 0.265]}
  - {shape: {box: [0.143, 0.224, 0.300]}, pose: [0.072, -0.559]}
