# sofa_test3_026: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000027: agent_radius=0.120 box=0.589x0.298 doorway=0.394 wall=0.197 yaw=1.644 rooms=1.522+1.489x1.522
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.562 m along y, more than the 0.394 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.692 m) puts it wholly past the wall
name: sofa_test3_026_2dof
bounds: [-1.836, -0.911, 1.672, 0.911]
robot: robots/disc_agent_r120.urdf
agent_start: [0.394, -0.421]
object: {name: bar, shape: {box: [0.589, 0.298, 0.100]}, start: [0.761, 0.012, -1.644], mass: 0.3}
goal: {center: [-0.841, -0.062], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.408, 0.100, 0.300]}, pose: [-0.082, -0.811]}
  - {shape: {box: [3.408, 0.100, 0.300]}, pose: [-0.082, 0.811]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [1.572, 0.000]}
  - {shape: {box: [0.100, 1.522, 0.300]}, pose: [-1.736, 0.000]}
  - {shape: {box: [0.197, 0.502, 0.300]}, pose: [-0.099, -0.510]}
  - {shape: {box: [0.197, 0.626, 0.300]}, pose: [-0.099, 0.448]}
