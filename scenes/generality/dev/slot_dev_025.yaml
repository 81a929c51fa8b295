# slot_dev_025: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 25: agent_radius=0.130 shape=stick aspect=3 object=0.409x0.136 walls=4 clearance=0.038 gap=0.336 slot=0.196 wall_thickness=0.109
name: slot_dev_025
bounds: [-3.873, -1.140, 3.873, 1.140]
robot: robots/disc_agent_r130.urdf
agent_start: [-3.388, -0.063]
object:
  shape: {box: [0.409, 0.136, 0.200]}
  start: [-3.083, -0.262]
goal: {center: [3.106, -0.283], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.109, 0.559, 0.4]}, pose: [-2.479, -0.861]}
  - {shape: {box: [0.109, 0.885, 0.4]}, pose: [-2.479, 0.057]}
  - {shape: {box: [0.109, 0.283, 0.4]}, pose: [-0.780, -0.999]}
  - {shape: {box: [0.109, 1.161, 0.4]}, pose: [-0.780, -0.081]}
  - {shape: {box: [0.109, 0.809, 0.4]}, pose: [0.700, -0.736]}
  - {shape: {box: [0.109, 0.635, 0.4]}, pose: [0.700, 0.183]}
  - {shape: {box: [0.109, 0.822, 0.4]}, pose: [2.459, -0.729]}
  - {shape: {box: [0.109, 0.622, 0.4]}, pose: [2.459, 0.189]}
  - {shape: {box: [0.317, 0.100, 0.4]}, pose: [-3.715, 0.450]}
  - {shape: {box: [0.687, 0.100, 0.4]}, pose: [-2.877, 0.450]}
  - {shape: {box: [0.368, 0.100, 0.4]}, pose: [-2.240, 0.450]}
  - {shape: {box: [0.886, 0.100, 0.4]}, pose: [-1.277, 0.450]}
  - {shape: {box: [0.804, 0.100, 0.4]}, pose: [-0.323, 0.450]}
  - {shape: {box: [0.230, 0.100, 0.4]}, pose: [0.530, 0.450]}
  - {shape: {box: [0.426, 0.100, 0.4]}, pose: [0.967, 0.450]}
  - {shape: {box: [0.888, 0.100, 0.4]}, pose: [1.960, 0.450]}
  - {shape: {box: [0.890, 0.100, 0.4]}, pose: [2.958, 0.450]}
  - {shape: {box: [0.134, 0.100, 0.4]}, pose: [3.806, 0.450]}
