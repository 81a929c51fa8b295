# sofa_test3_036: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000037: agent_radius=0.200 box=0.540x0.176 doorway=0.440 wall=0.122 yaw=1.811 rooms=1.426+1.440x1.426
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.592 m) puts it wholly past the wall
name: sofa_test3_036_2dof
bounds: [-1.576, -0.863, 1.712, 0.863]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.462, -0.414]
object: {name: bar, shape: {box: [0.540, 0.176, 0.100]}, start: [-0.713, 0.087, 1.811], mass: 0.3}
goal: {center: [0.742, 0.087], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.188, 0.100, 0.300]}, pose: [0.068, -0.763]}
  - {shape: {box: [3.188, 0.100, 0.300]}, pose: [0.068, 0.763]}
  - {shape: {box: [0.100, 1.426, 0.300]}, pose: [-1.476, 0.000]}
  - {shape: {box: [0.100, 1.426, 0.300]}, pose: [1.612, 0.000]}
  - {shape: {box: [0.122, 0.580, 0.300]}, pose: [0.061, -0.423]}
  - {shape: {box: [0.122, 0.406, 0.300]}, pose: [0.061, 0.510]}
