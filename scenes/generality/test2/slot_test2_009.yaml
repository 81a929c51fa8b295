# slot_test2_009: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000009: agent_radius=0.240 shape=stick aspect=5 object=1.121x0.224 walls=4 clearance=0.039 gap=0.558 slot=0.284 wall_thickness=0.821
name: slot_test2_009
bounds: [-8.427, -1.425, 8.427, 1.425]
robot: robots/disc_agent_r240.urdf
agent_start: [-6.759, -0.524]
object:
  shape: {box: [1.121, 0.224, 0.200]}
  start: [-7.253, -1.172]
goal: {center: [6.883, -0.056], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.821, 1.115, 0.4]}, pose: [-5.296, -0.868]}
  - {shape: {box: [0.821, 0.761, 0.4]}, pose: [-5.296, 0.355]}
  - {shape: {box: [0.821, 0.634, 0.4]}, pose: [-1.765, -1.108]}
  - {shape: {box: [0.821, 1.242, 0.4]}, pose: [-1.765, 0.114]}
  - {shape: {box: [0.821, 1.524, 0.4]}, pose: [1.816, -0.663]}
  - {shape: {box: [0.821, 0.352, 0.4]}, pose: [1.816, 0.559]}
  - {shape: {box: [0.821, 0.336, 0.4]}, pose: [5.396, -1.257]}
  - {shape: {box: [0.821, 1.540, 0.4]}, pose: [5.396, -0.035]}
  - {shape: {box: [1.928, 0.100, 0.4]}, pose: [-7.463, 0.685]}
  - {shape: {box: [0.234, 0.100, 0.4]}, pose: [-5.824, 0.685]}
  - {shape: {box: [0.966, 0.100, 0.4]}, pose: [-4.403, 0.685]}
  - {shape: {box: [1.186, 0.100, 0.4]}, pose: [-2.769, 0.685]}
  - {shape: {box: [1.455, 0.100, 0.4]}, pose: [-0.627, 0.685]}
  - {shape: {box: [0.747, 0.100, 0.4]}, pose: [1.032, 0.685]}
  - {shape: {box: [2.069, 0.100, 0.4]}, pose: [3.261, 0.685]}
  - {shape: {box: [0.133, 0.100, 0.4]}, pose: [4.919, 0.685]}
  - {shape: {box: [1.034, 0.100, 0.4]}, pose: [6.324, 0.685]}
  - {shape: {box: [1.028, 0.100, 0.4]}, pose: [7.913, 0.685]}
