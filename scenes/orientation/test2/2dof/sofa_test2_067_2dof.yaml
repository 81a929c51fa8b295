# sofa_test2_067: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000069: agent_radius=0.140 box=0.563x0.206 doorway=0.320 wall=0.175 yaw=1.618 rooms=1.392+1.463x1.392
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.538 m along y, more than the 0.320 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.656 m) puts it wholly past the wall
name: sofa_test2_067_2dof
bounds: [-1.542, -0.846, 1.788, 0.846]
robot: robots/disc_agent_r140.urdf
agent_start: [-0.522, 0.441]
object: {name: bar, shape: {box: [0.563, 0.206, 0.100]}, start: [-0.696, -0.159, 1.618], mass: 0.3}
goal: {center: [0.807, 0.176], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.230, 0.100, 0.300]}, pose: [0.123, -0.746]}
  - {shape: {box: [3.230, 0.100, 0.300]}, pose: [0.123, 0.746]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [-1.442, 0.000]}
  - {shape: {box: [0.100, 1.392, 0.300]}, pose: [1.688, 0.000]}
  - {shape: {box: [0.175, 0.712, 0.300]}, pose: [0.088, -0.340]}
  - {shape: {box: [0.175, 0.360, 0.300]}, pose: [0.088, 0.516]}
