# sofa_test2_069: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000071: agent_radius=0.220 box=0.695x0.269 doorway=0.480 wall=0.196 yaw=1.722 rooms=1.700+1.595x1.700
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.664 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.744 m) puts it wholly past the wall
name: sofa_test2_069_2dof
bounds: [-1.941, -1.000, 1.850, 1.000]
robot: robots/disc_agent_r220.urdf
agent_start: [0.693, -0.533]
object: {name: bar, shape: {box: [0.695, 0.269, 0.100]}, start: [0.850, 0.356, 1.722], mass: 0.3}
goal: {center: [-0.894, -0.021], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.691, 0.100, 0.300]}, pose: [-0.045, 0.900]}
  - {shape: {box: [3.691, 0.100, 0.300]}, pose: [-0.045, -0.900]}
  - {shape: {box: [0.100, 1.700, 0.300]}, pose: [1.750, -0.000]}
  - {shape: {box: [0.100, 1.700, 0.300]}, pose: [-1.841, -0.000]}
  - {shape: {box: [0.196, 0.631, 0.300]}, pose: [-0.098, 0.535]}
  - {shape: {box: [0.196, 0.589, 0.300]}, pose: [-0.098, -0.556]}
