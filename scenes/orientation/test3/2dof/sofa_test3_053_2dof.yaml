# sofa_test3_053: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000054: agent_radius=0.200 box=0.540x0.190 doorway=0.440 wall=0.232 yaw=1.639 rooms=1.448+1.440x1.448
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.702 m) puts it wholly past the wall
name: sofa_test3_053_2dof
bounds: [-1.822, -0.874, 1.598, 0.874]
robot: robots/disc_agent_r200.urdf
agent_start: [0.625, -0.289]
object: {name: bar, shape: {box: [0.540, 0.190, 0.100]}, start: [0.724, 0.238, -1.639], mass: 0.3}
goal: {center: [-0.852, -0.380], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.320, 0.100, 0.300]}, pose: [-0.112, -0.774]}
  - {shape: {box: [3.320, 0.100, 0.300]}, pose: [-0.112, 0.774]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [1.498, 0.000]}
  - {shape: {box: [0.100, 1.448, 0.300]}, pose: [-1.722, 0.000]}
  - {shape: {box: [0.232, 0.124, 0.300]}, pose: [-0.116, -0.662]}
  - {shape: {box: [0.232, 0.884, 0.300]}, pose: [-0.116, 0.282]}
