# sofa_test2_016: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000017: agent_radius=0.200 box=0.818x0.287 doorway=0.440 wall=0.154 yaw=1.436 rooms=1.772+1.718x1.772
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.781 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.763 m) puts it wholly past the wall
name: sofa_test2_016_2dof
bounds: [-1.922, -1.036, 2.022, 1.036]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.057, 0.504]
object: {name: bar, shape: {box: [0.818, 0.287, 0.100]}, start: [-0.886, -0.159, 1.436], mass: 0.3}
goal: {center: [0.913, -0.274], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.844, 0.100, 0.300]}, pose: [0.050, -0.936]}
  - {shape: {box: [3.844, 0.100, 0.300]}, pose: [0.050, 0.936]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [-1.822, 0.000]}
  - {shape: {box: [0.100, 1.772, 0.300]}, pose: [1.922, 0.000]}
  - {shape: {box: [0.154, 0.392, 0.300]}, pose: [0.077, -0.690]}
  - {shape: {box: [0.154, 0.940, 0.300]}, pose: [0.077, 0.416]}
