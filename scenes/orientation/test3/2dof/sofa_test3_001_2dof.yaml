# sofa_test3_001: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000001: agent_radius=0.170 box=0.510x0.270 doorway=0.380 wall=0.190 yaw=1.752 rooms=1.518+1.410x1.518
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.487 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.645 m) puts it wholly past the wall
name: sofa_test3_001_2dof
bounds: [-1.668, -0.909, 1.750, 0.909]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.226, -0.357]
object: {name: bar, shape: {box: [0.510, 0.270, 0.100]}, start: [-0.759, 0.210, -1.752], mass: 0.3}
goal: {center: [0.795, -0.023], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.318, 0.100, 0.300]}, pose: [0.041, 0.809]}
  - {shape: {box: [3.318, 0.100, 0.300]}, pose: [0.041, -0.809]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [-1.568, -0.000]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [1.650, -0.000]}
  - {shape: {box: [0.190, 0.592, 0.300]}, pose: [0.095, 0.463]}
  - {shape: {box: [0.190, 0.546, 0.300]}, pose: [0.095, -0.486]}
