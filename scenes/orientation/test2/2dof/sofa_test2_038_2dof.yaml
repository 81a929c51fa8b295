# sofa_test2_038: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000039: agent_radius=0.230 box=0.600x0.153 doorway=0.500 wall=0.157 yaw=1.844 rooms=1.474+1.500x1.474
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.657 m) puts it wholly past the wall
name: sofa_test2_038_2dof
bounds: [-1.807, -0.887, 1.624, 0.887]
robot: robots/disc_agent_r230.urdf
agent_start: [1.037, 0.418]
object: {name: bar, shape: {box: [0.600, 0.153, 0.100]}, start: [0.737, -0.332, -1.844], mass: 0.3}
goal: {center: [-0.807, -0.285], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.331, 0.100, 0.300]}, pose: [-0.092, -0.787]}
  - {shape: {box: [3.331, 0.100, 0.300]}, pose: [-0.092, 0.787]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [1.524, 0.000]}
  - {shape: {box: [0.100, 1.474, 0.300]}, pose: [-1.707, 0.000]}
  - {shape: {box: [0.157, 0.202, 0.300]}, pose: [-0.079, -0.636]}
  - {shape: {box: [0.157, 0.772, 0.300]}, pose: [-0.079, 0.351]}
