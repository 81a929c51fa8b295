# shutin_test2_040: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000059: agent_radius=0.220 kind=corner corner=0.562 room=3.280x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_040
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [1.359, 0.919]
object: {name: target, shape: {box: [0.234, 0.234, 0.200]}, start: [-0.210, -0.832]}
goal: {center: [-1.241, 0.832], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.652, 0.100, 0.200]}, start: [1.304, 0.588]}   # bar
  - {name: side, shape: {box: [0.100, 0.547, 0.200]}, start: [1.028, 0.916]}   # bar
