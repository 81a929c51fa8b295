# sofa_test3_024: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000025: agent_radius=0.190 box=0.542x0.226 doorway=0.420 wall=0.185 yaw=1.823 rooms=1.492+1.442x1.492
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.518 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.656 m) puts it wholly past the wall
name: sofa_test3_024_2dof
bounds: [-1.777, -0.896, 1.642, 0.896]
robot: robots/disc_agent_r190.urdf
agent_start: [0.333, 0.465]
object: {name: bar, shape: {box: [0.542, 0.226, 0.100]}, start: [0.746, -0.066, -1.823], mass: 0.3}
goal: {center: [-0.806, 0.172], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.068, -0.796]}
  - {shape: {box: [3.319, 0.100, 0.300]}, pose: [-0.068, 0.796]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [1.542, 0.000]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [-1.677, 0.000]}
  - {shape: {box: [0.185, 0.708, 0.300]}, pose: [-0.093, -0.392]}
  - {shape: {box: [0.185, 0.364, 0.300]}, pose: [-0.093, 0.564]}
