# slot_dev_024: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 24: agent_radius=0.190 shape=stick aspect=4 object=0.972x0.243 walls=2 clearance=0.030 gap=0.440 slot=0.303 wall_thickness=0.672
name: slot_dev_024
bounds: [-4.122, -1.070, 4.122, 1.070]
robot: robots/disc_agent_r190.urdf
agent_start: [-2.162, -0.442]
object:
  shape: {box: [0.972, 0.243, 0.200]}
  start: [-2.866, -0.628]
goal: {center: [3.456, -0.362], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.672, 0.748, 0.4]}, pose: [-1.346, -0.696]}
  - {shape: {box: [0.672, 0.470, 0.4]}, pose: [-1.346, 0.215]}
  - {shape: {box: [0.672, 0.701, 0.4]}, pose: [1.756, -0.720]}
  - {shape: {box: [0.672, 0.516, 0.4]}, pose: [1.756, 0.192]}
  - {shape: {box: [0.224, 0.100, 0.4]}, pose: [-4.010, 0.400]}
  - {shape: {box: [1.776, 0.100, 0.4]}, pose: [-2.570, 0.400]}
  - {shape: {box: [0.548, 0.100, 0.4]}, pose: [-0.736, 0.400]}
  - {shape: {box: [1.442, 0.100, 0.4]}, pose: [0.699, 0.400]}
  - {shape: {box: [0.679, 0.100, 0.4]}, pose: [2.431, 0.400]}
  - {shape: {box: [0.911, 0.100, 0.4]}, pose: [3.667, 0.400]}
