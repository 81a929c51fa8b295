# sofa_test_007: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000007: agent_radius=0.150 box=0.440x0.227 doorway=0.340 wall=0.121 yaw=1.772 rooms=1.372+1.340x1.372
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.420 m along y, more than the 0.340 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.541 m) puts it wholly past the wall
name: sofa_test_007_2dof
bounds: [-1.522, -0.836, 1.611, 0.836]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.631, -0.241]
object: {name: bar, shape: {box: [0.440, 0.227, 0.100]}, start: [-0.686, 0.264, 1.772], mass: 0.3}
goal: {center: [0.691, 0.001], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.033, 0.100, 0.300]}, pose: [0.044, -0.736]}
  - {shape: {box: [3.033, 0.100, 0.300]}, pose: [0.044, 0.736]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [-1.422, 0.000]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [1.511, 0.000]}
  - {shape: {box: [0.121, 0.517, 0.300]}, pose: [0.061, -0.428]}
  - {shape: {box: [0.121, 0.515, 0.300]}, pose: [0.061, 0.429]}
