# sofa_test2_065: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000067: agent_radius=0.170 box=0.492x0.274 doorway=0.380 wall=0.105 yaw=1.303 rooms=1.516+1.392x1.516
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.470 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.551 m) puts it wholly past the wall
name: sofa_test2_065_2dof
bounds: [-1.666, -0.908, 1.647, 0.908]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.201, 0.441]
object: {name: bar, shape: {box: [0.492, 0.274, 0.100]}, start: [-0.758, -0.096, -1.303], mass: 0.3}
goal: {center: [0.701, -0.036], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.213, 0.100, 0.300]}, pose: [-0.010, 0.808]}
  - {shape: {box: [3.213, 0.100, 0.300]}, pose: [-0.010, -0.808]}
  - {shape: {box: [0.100, 1.516, 0.300]}, pose: [-1.566, -0.000]}
  - {shape: {box: [0.100, 1.516, 0.300]}, pose: [1.547, -0.000]}
  - {shape: {box: [0.105, 0.604, 0.300]}, pose: [0.053, 0.456]}
  - {shape: {box: [0.105, 0.532, 0.300]}, pose: [0.053, -0.492]}
