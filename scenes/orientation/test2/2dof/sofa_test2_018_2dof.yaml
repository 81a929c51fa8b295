# sofa_test2_018: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000019: agent_radius=0.160 box=0.697x0.296 doorway=0.360 wall=0.219 yaw=1.341 rooms=1.648+1.597x1.648
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.666 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.768 m) puts it wholly past the wall
name: sofa_test2_018_2dof
bounds: [-1.966, -0.974, 1.798, 0.974]
robot: robots/disc_agent_r160.urdf
agent_start: [0.229, -0.301]
object: {name: bar, shape: {box: [0.697, 0.296, 0.100]}, start: [0.824, -0.383, 1.341], mass: 0.3}
goal: {center: [-0.918, 0.237], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.664, 0.100, 0.300]}, pose: [-0.084, 0.874]}
  - {shape: {box: [3.664, 0.100, 0.300]}, pose: [-0.084, -0.874]}
  - {shape: {box: [0.100, 1.648, 0.300]}, pose: [1.698, -0.000]}
  - {shape: {box: [0.100, 1.648, 0.300]}, pose: [-1.866, -0.000]}
  - {shape: {box: [0.219, 0.407, 0.300]}, pose: [-0.110, 0.620]}
  - {shape: {box: [0.219, 0.881, 0.300]}, pose: [-0.110, -0.383]}
