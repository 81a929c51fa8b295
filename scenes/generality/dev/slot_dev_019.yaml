# slot_dev_019: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 19: agent_radius=0.210 shape=stick aspect=2 object=0.562x0.281 walls=1 clearance=0.034 gap=0.488 slot=0.341 wall_thickness=0.262
name: slot_dev_019
bounds: [-2.106, -1.320, 2.106, 1.320]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.774, -0.375]
object:
  shape: {box: [0.562, 0.281, 0.200]}
  start: [-0.630, 0.128]
goal: {center: [1.696, -0.318], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.262, 0.334, 0.4]}, pose: [-0.095, -1.153]}
  - {shape: {box: [0.262, 1.166, 0.4]}, pose: [-0.095, -0.063]}
  - {shape: {box: [0.123, 0.100, 0.4]}, pose: [-2.044, 0.470]}
  - {shape: {box: [1.269, 0.100, 0.4]}, pose: [-0.861, 0.470]}
  - {shape: {box: [1.268, 0.100, 0.4]}, pose: [0.670, 0.470]}
  - {shape: {box: [0.314, 0.100, 0.4]}, pose: [1.949, 0.470]}
