# sofa_test3_030: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000031: agent_radius=0.110 box=0.398x0.206 doorway=0.286 wall=0.143 yaw=1.280 rooms=1.246+1.298x1.246
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.380 m along y, more than the 0.286 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.542 m) puts it wholly past the wall
name: sofa_test3_030_2dof
bounds: [-1.396, -0.773, 1.591, 0.773]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.926, 0.384]
object: {name: bar, shape: {box: [0.398, 0.206, 0.100]}, start: [-0.623, -0.339, 1.280], mass: 0.3}
goal: {center: [0.692, 0.158], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.887, 0.100, 0.300]}, pose: [0.098, -0.673]}
  - {shape: {box: [2.887, 0.100, 0.300]}, pose: [0.098, 0.673]}
  - {shape: {box: [0.100, 1.246, 0.300]}, pose: [-1.296, 0.000]}
  - {shape: {box: [0.100, 1.246, 0.300]}, pose: [1.491, 0.000]}
  - {shape: {box: [0.143, 0.638, 0.300]}, pose: [0.072, -0.304]}
  - {shape: {box: [0.143, 0.322, 0.300]}, pose: [0.072, 0.462]}
