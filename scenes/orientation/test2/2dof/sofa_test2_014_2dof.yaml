# sofa_test2_014: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000015: agent_radius=0.160 box=0.460x0.152 doorway=0.360 wall=0.172 yaw=1.599 rooms=1.276+1.360x1.276
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.439 m along y, more than the 0.360 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.602 m) puts it wholly past the wall
name: sofa_test2_014_2dof
bounds: [-1.426, -0.788, 1.682, 0.788]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.755, 0.237]
object: {name: bar, shape: {box: [0.460, 0.152, 0.100]}, start: [-0.638, -0.247, 1.599], mass: 0.3}
goal: {center: [0.752, 0.116], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.008, 0.100, 0.300]}, pose: [0.128, -0.688]}
  - {shape: {box: [3.008, 0.100, 0.300]}, pose: [0.128, 0.688]}
  - {shape: {box: [0.100, 1.276, 0.300]}, pose: [-1.326, 0.000]}
  - {shape: {box: [0.100, 1.276, 0.300]}, pose: [1.582, 0.000]}
  - {shape: {box: [0.172, 0.574, 0.300]}, pose: [0.086, -0.351]}
  - {shape: {box: [0.172, 0.342, 0.300]}, pose: [0.086, 0.467]}
