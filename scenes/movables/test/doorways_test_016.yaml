# doorways_test_016: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000016: agent_radius=0.170 doors=6 doorway=0.460 room=1.680x2.140
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_016
bounds: [-6.300, -1.070, 6.300, 1.070]
robot: robots/disc_agent_r170.urdf
agent_start: [-5.851, 0.279]
object: {name: target, shape: {box: [0.232, 0.232, 0.200]}, start: [-5.719, -0.772]}
goal: {center: [5.461, 0.163], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.651, 0.4]}, pose: [-4.450, -0.745]}
  - {shape: {box: [0.340, 0.929, 0.4]}, pose: [-4.450, 0.605]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-4.585, -0.394]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-4.315, -0.394]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-4.585, 0.116]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-4.315, 0.116]}
  - {shape: {box: [0.100, 0.616, 0.4]}, pose: [-2.550, -0.762]}
  - {shape: {box: [0.100, 1.064, 0.4]}, pose: [-2.550, 0.538]}
  - {shape: {box: [0.100, 0.734, 0.4]}, pose: [-0.770, -0.703]}
  - {shape: {box: [0.100, 0.946, 0.4]}, pose: [-0.770, 0.597]}
  - {shape: {box: [0.100, 1.255, 0.4]}, pose: [1.010, -0.443]}
  - {shape: {box: [0.100, 0.425, 0.4]}, pose: [1.010, 0.858]}
  - {shape: {box: [0.100, 0.618, 0.4]}, pose: [2.790, -0.761]}
  - {shape: {box: [0.100, 1.062, 0.4]}, pose: [2.790, 0.539]}
  - {shape: {box: [0.100, 0.452, 0.4]}, pose: [4.570, -0.844]}
  - {shape: {box: [0.100, 1.228, 0.4]}, pose: [4.570, 0.456]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.556, 0.200]}, start: [-4.450, -0.139]}   # box
  - {name: plug2, shape: {box: [0.100, 0.660, 0.200]}, start: [-2.680, -0.224]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.660, 0.200]}, start: [-0.900, -0.106]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.660, 0.200]}, start: [1.140, 0.415]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.660, 0.200]}, start: [2.920, -0.222]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.660, 0.200]}, start: [4.700, -0.388]}   # bar
