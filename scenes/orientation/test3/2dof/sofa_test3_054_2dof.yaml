# sofa_test3_054: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000055: agent_radius=0.240 box=0.620x0.253 doorway=0.520 wall=0.112 yaw=1.641 rooms=1.664+1.520x1.664
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.592 m along y, more than the 0.520 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.622 m) puts it wholly past the wall
name: sofa_test3_054_2dof
bounds: [-1.782, -0.982, 1.814, 0.982]
robot: robots/disc_agent_r240.urdf
agent_start: [1.248, -0.438]
object: {name: bar, shape: {box: [0.620, 0.253, 0.100]}, start: [0.832, 0.144, -1.641], mass: 0.3}
goal: {center: [-0.772, -0.013], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.496, 0.100, 0.300]}, pose: [0.016, -0.882]}
  - {shape: {box: [3.496, 0.100, 0.300]}, pose: [0.016, 0.882]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [1.714, 0.000]}
  - {shape: {box: [0.100, 1.664, 0.300]}, pose: [-1.682, 0.000]}
  - {shape: {box: [0.112, 0.559, 0.300]}, pose: [-0.056, -0.553]}
  - {shape: {box: [0.112, 0.585, 0.300]}, pose: [-0.056, 0.540]}
