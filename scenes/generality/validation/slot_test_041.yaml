# slot_test_041: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000041: agent_radius=0.200 shape=stick aspect=4 object=0.597x0.149 walls=3 clearance=0.013 gap=0.426 slot=0.209 wall_thickness=0.297
name: slot_test_041
bounds: [-4.500, -1.135, 4.500, 1.135]
robot: robots/disc_agent_r200.urdf
agent_start: [-4.096, -0.161]
object:
  shape: {box: [0.597, 0.149, 0.200]}
  start: [-3.566, -0.590]
goal: {center: [2.758, 0.000], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.297, 0.609, 0.4]}, pose: [-2.422, -0.830]}
  - {shape: {box: [0.297, 0.832, 0.4]}, pose: [-2.422, 0.099]}
  - {shape: {box: [0.297, 0.605, 0.4]}, pose: [0.015, -0.832]}
  - {shape: {box: [0.297, 0.836, 0.4]}, pose: [0.015, 0.097]}
  - {shape: {box: [0.297, 1.065, 0.4]}, pose: [2.182, -0.603]}
  - {shape: {box: [0.297, 0.377, 0.4]}, pose: [2.182, 0.327]}
  - {shape: {box: [0.589, 0.100, 0.4]}, pose: [-4.206, 0.465]}
  - {shape: {box: [0.915, 0.100, 0.4]}, pose: [-3.028, 0.465]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [-1.982, 0.465]}
  - {shape: {box: [1.132, 0.100, 0.4]}, pose: [-0.699, 0.465]}
  - {shape: {box: [0.384, 0.100, 0.4]}, pose: [0.356, 0.465]}
  - {shape: {box: [1.060, 0.100, 0.4]}, pose: [1.503, 0.465]}
  - {shape: {box: [1.028, 0.100, 0.4]}, pose: [2.845, 0.465]}
  - {shape: {box: [0.716, 0.100, 0.4]}, pose: [4.143, 0.465]}
