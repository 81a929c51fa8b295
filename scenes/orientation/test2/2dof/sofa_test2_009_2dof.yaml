# sofa_test2_009: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000009: agent_radius=0.230 box=0.600x0.181 doorway=0.500 wall=0.180 yaw=1.420 rooms=1.518+1.500x1.518
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.573 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.680 m) puts it wholly past the wall
name: sofa_test2_009_2dof
bounds: [-1.668, -0.909, 1.830, 0.909]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.331, 0.117]
object: {name: bar, shape: {box: [0.600, 0.181, 0.100]}, start: [-0.759, -0.308, 1.420], mass: 0.3}
goal: {center: [0.830, 0.325], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.398, 0.100, 0.300]}, pose: [0.081, -0.809]}
  - {shape: {box: [3.398, 0.100, 0.300]}, pose: [0.081, 0.809]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [-1.568, 0.000]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [1.730, 0.000]}
  - {shape: {box: [0.180, 0.834, 0.300]}, pose: [0.090, -0.342]}
  - {shape: {box: [0.180, 0.184, 0.300]}, pose: [0.090, 0.667]}
