# sofa_test3_049: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000050: agent_radius=0.190 box=0.520x0.160 doorway=0.420 wall=0.186 yaw=1.572 rooms=1.372+1.420x1.372
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.646 m) puts it wholly past the wall
name: sofa_test3_049_2dof
bounds: [-1.522, -0.836, 1.756, 0.836]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.130, -0.287]
object: {name: bar, shape: {box: [0.520, 0.160, 0.100]}, start: [-0.686, 0.283, -1.572], mass: 0.3}
goal: {center: [0.796, 0.046], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.178, 0.100, 0.300]}, pose: [0.117, 0.736]}
  - {shape: {box: [3.178, 0.100, 0.300]}, pose: [0.117, -0.736]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [-1.422, -0.000]}
  - {shape: {box: [0.100, 1.372, 0.300]}, pose: [1.656, -0.000]}
  - {shape: {box: [0.186, 0.430, 0.300]}, pose: [0.093, 0.471]}
  - {shape: {box: [0.186, 0.522, 0.300]}, pose: [0.093, -0.425]}
