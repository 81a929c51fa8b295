# sofa_test2_028: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000029: agent_radius=0.230 box=0.694x0.304 doorway=0.500 wall=0.133 yaw=1.502 rooms=1.774+1.594x1.774
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.663 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.680 m) puts it wholly past the wall
name: sofa_test2_028_2dof
bounds: [-1.924, -1.037, 1.877, 1.037]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.039, -0.428]
object: {name: bar, shape: {box: [0.694, 0.304, 0.100]}, start: [-0.887, 0.258, 1.502], mass: 0.3}
goal: {center: [0.830, 0.044], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.701, 0.100, 0.300]}, pose: [-0.023, -0.937]}
  - {shape: {box: [3.701, 0.100, 0.300]}, pose: [-0.023, 0.937]}
  - {shape: {box: [0.100, 1.774, 0.300]}, pose: [-1.824, 0.000]}
  - {shape: {box: [0.100, 1.774, 0.300]}, pose: [1.777, 0.000]}
  - {shape: {box: [0.133, 0.681, 0.300]}, pose: [0.067, -0.547]}
  - {shape: {box: [0.133, 0.593, 0.300]}, pose: [0.067, 0.591]}
