# sofa_test2_042: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000043: agent_radius=0.200 box=0.540x0.170 doorway=0.440 wall=0.191 yaw=1.399 rooms=1.416+1.440x1.416
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.661 m) puts it wholly past the wall
name: sofa_test2_042_2dof
bounds: [-1.566, -0.858, 1.781, 0.858]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.271, -0.295]
object: {name: bar, shape: {box: [0.540, 0.170, 0.100]}, start: [-0.708, 0.159, 1.399], mass: 0.3}
goal: {center: [0.811, -0.118], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.247, 0.100, 0.300]}, pose: [0.108, -0.758]}
  - {shape: {box: [3.247, 0.100, 0.300]}, pose: [0.108, 0.758]}
  - {shape: {box: [0.100, 1.416, 0.300]}, pose: [-1.466, 0.000]}
  - {shape: {box: [0.100, 1.416, 0.300]}, pose: [1.681, 0.000]}
  - {shape: {box: [0.191, 0.370, 0.300]}, pose: [0.096, -0.523]}
  - {shape: {box: [0.191, 0.606, 0.300]}, pose: [0.096, 0.405]}
