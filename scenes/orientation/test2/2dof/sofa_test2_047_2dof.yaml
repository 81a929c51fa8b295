# sofa_test2_047: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000048: agent_radius=0.180 box=0.624x0.229 doorway=0.400 wall=0.277 yaw=1.625 rooms=1.528+1.524x1.528
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.596 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.789 m) puts it wholly past the wall
name: sofa_test2_047_2dof
bounds: [-1.678, -0.914, 1.951, 0.914]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.327, 0.305]
object: {name: bar, shape: {box: [0.624, 0.229, 0.100]}, start: [-0.764, -0.342, 1.625], mass: 0.3}
goal: {center: [0.939, 0.236], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.529, 0.100, 0.300]}, pose: [0.137, -0.814]}
  - {shape: {box: [3.529, 0.100, 0.300]}, pose: [0.137, 0.814]}
  - {shape: {box: [0.100, 1.528, 0.300]}, pose: [-1.578, 0.000]}
  - {shape: {box: [0.100, 1.528, 0.300]}, pose: [1.851, 0.000]}
  - {shape: {box: [0.277, 0.800, 0.300]}, pose: [0.139, -0.364]}
  - {shape: {box: [0.277, 0.328, 0.300]}, pose: [0.139, 0.600]}
