# clutter_test_011: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000014: agent_radius=0.190 movables=9 room=4.446x3.427
# feasible by reference: reference: 5 blocker(s) parked; m6 to (0.38, 0.61); m3 to (-0.05, 0.53); m1 to (-0.93, 0.52); m2 to (-1.42, 0.42); m7 to (1.17, 1.42)
name: clutter_test_011
bounds: [-2.223, -1.714, 2.223, 1.714]
robot: robots/disc_agent_r190.urdf
agent_start: [1.593, 0.453]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [1.722, -0.950]}
goal: {center: [-1.279, -1.313], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.347, 0.116, 0.200], pose: [-0.000, -0.115]}, {box: [0.116, 0.231, 0.200], pose: [0.115, 0.058]}]}, start: [-0.929, -0.522]}   # ell
  - {name: m2, shape: {cylinder: [0.156, 0.200]}, start: [-1.382, -0.337]}   # cylinder
  - {name: m3, shape: {cylinder: [0.178, 0.200]}, start: [0.432, -0.632]}   # cylinder
  - {name: m4, shape: {box: [0.112, 0.378, 0.200]}, start: [1.893, 0.952]}   # bar
  - {name: m5, shape: {cylinder: [0.147, 0.200]}, start: [-1.767, -1.248]}   # cylinder
  - {name: m6, shape: {compound: [{box: [0.402, 0.090, 0.200], pose: [-0.000, 0.156]}, {box: [0.090, 0.312, 0.200], pose: [0.156, -0.045]}]}, start: [0.943, -0.513]}   # ell
  - {name: m7, shape: {box: [0.328, 0.115, 0.200]}, start: [-0.989, -1.141]}   # bar
  - {name: m8, shape: {compound: [{box: [0.482, 0.110, 0.200], pose: [0.000, -0.186]}, {box: [0.110, 0.372, 0.200], pose: [-0.186, 0.055]}]}, start: [0.597, -1.344]}   # ell
  - {name: m9, shape: {cylinder: [0.170, 0.200]}, start: [1.885, 1.471]}   # cylinder
