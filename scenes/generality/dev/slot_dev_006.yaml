# slot_dev_006: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 6: agent_radius=0.200 shape=stick aspect=3 object=0.591x0.197 walls=3 clearance=0.019 gap=0.438 slot=0.257 wall_thickness=0.291
name: slot_dev_006
bounds: [-4.476, -1.270, 4.476, 1.270]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.615, -0.205]
object:
  shape: {box: [0.591, 0.197, 0.200]}
  start: [-2.940, 0.051]
goal: {center: [3.436, -0.921], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.291, 0.722, 0.4]}, pose: [-2.181, -0.909]}
  - {shape: {box: [0.291, 0.662, 0.4]}, pose: [-2.181, 0.039]}
  - {shape: {box: [0.291, 0.359, 0.4]}, pose: [0.060, -1.090]}
  - {shape: {box: [0.291, 1.024, 0.4]}, pose: [0.060, -0.142]}
  - {shape: {box: [0.291, 0.315, 0.4]}, pose: [2.371, -1.113]}
  - {shape: {box: [0.291, 1.069, 0.4]}, pose: [2.371, -0.164]}
  - {shape: {box: [0.183, 0.100, 0.4]}, pose: [-4.385, 0.320]}
  - {shape: {box: [1.529, 0.100, 0.4]}, pose: [-3.091, 0.320]}
  - {shape: {box: [0.566, 0.100, 0.4]}, pose: [-1.752, 0.320]}
  - {shape: {box: [0.946, 0.100, 0.4]}, pose: [-0.558, 0.320]}
  - {shape: {box: [0.480, 0.100, 0.4]}, pose: [0.446, 0.320]}
  - {shape: {box: [1.102, 0.100, 0.4]}, pose: [1.675, 0.320]}
  - {shape: {box: [0.279, 0.100, 0.4]}, pose: [2.656, 0.320]}
  - {shape: {box: [1.243, 0.100, 0.4]}, pose: [3.855, 0.320]}
