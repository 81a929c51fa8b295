# shutin_test2_014: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000021: agent_radius=0.100 kind=corner corner=0.437 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_014
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.281, -0.981]
object: {name: target, shape: {cylinder: [0.136, 0.200]}, start: [0.026, 0.512]}
goal: {center: [0.061, -0.797], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.527, 0.100, 0.200]}, start: [-1.226, -0.713]}   # bar
  - {name: side, shape: {box: [0.100, 0.422, 0.200]}, start: [-1.013, -0.979]}   # bar
