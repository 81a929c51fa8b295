# sofa_test2_033: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000034: agent_radius=0.110 box=0.477x0.303 doorway=0.377 wall=0.153 yaw=1.856 rooms=1.454+1.377x1.454
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.456 m along y, more than the 0.377 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.591 m) puts it wholly past the wall
name: sofa_test2_033_2dof
bounds: [-1.604, -0.877, 1.680, 0.877]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.395, 0.499]
object: {name: bar, shape: {box: [0.477, 0.303, 0.100]}, start: [-0.727, -0.255, -1.856], mass: 0.3}
goal: {center: [0.741, -0.373], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [0.038, 0.777]}
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [0.038, -0.777]}
  - {shape: {box: [0.100, 1.454, 0.300]}, pose: [-1.504, -0.000]}
  - {shape: {box: [0.100, 1.454, 0.300]}, pose: [1.580, -0.000]}
  - {shape: {box: [0.153, 0.912, 0.300]}, pose: [0.077, 0.271]}
  - {shape: {box: [0.153, 0.165, 0.300]}, pose: [0.077, -0.644]}
