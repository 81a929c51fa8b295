# slot_dev_012: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 12: agent_radius=0.250 shape=stick aspect=3 object=1.186x0.395 walls=4 clearance=0.018 gap=0.536 slot=0.455 wall_thickness=0.886 mesh_walls=stl_mm
name: slot_dev_012
bounds: [-8.412, -1.420, 8.412, 1.420]
robot: robots/disc_agent_r250.urdf
agent_start: [-7.507, -0.879]
object:
  shape: {box: [1.186, 0.395, 0.200]}
  start: [-6.547, -0.103]
goal: {center: [7.584, -0.176], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.250, 0.100, 0.4]}, pose: [-7.287, 0.630]}
  - {shape: {box: [0.084, 0.100, 0.4]}, pose: [-5.584, 0.630]}
  - {shape: {box: [1.806, 0.100, 0.4]}, pose: [-3.753, 0.630]}
  - {shape: {box: [0.158, 0.100, 0.4]}, pose: [-2.235, 0.630]}
  - {shape: {box: [0.995, 0.100, 0.4]}, pose: [-0.772, 0.630]}
  - {shape: {box: [1.059, 0.100, 0.4]}, pose: [0.791, 0.630]}
  - {shape: {box: [1.144, 0.100, 0.4]}, pose: [2.778, 0.630]}
  - {shape: {box: [0.970, 0.100, 0.4]}, pose: [4.371, 0.630]}
  - {shape: {box: [0.115, 0.100, 0.4]}, pose: [5.800, 0.630]}
  - {shape: {box: [2.019, 0.100, 0.4]}, pose: [7.402, 0.630]}
  - {shape: {mesh: {file: meshes/slot_dev_012_wall1.stl, scale: 0.001}}, pose: [-5.099, -0.823]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall2.stl, scale: 0.001}}, pose: [-5.099, 0.454]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall3.stl, scale: 0.001}}, pose: [-1.713, -0.938]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall4.stl, scale: 0.001}}, pose: [-1.713, 0.339]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall5.stl, scale: 0.001}}, pose: [1.763, -0.743]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall6.stl, scale: 0.001}}, pose: [1.763, 0.535]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall7.stl, scale: 0.001}}, pose: [5.299, -0.741]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_012_wall8.stl, scale: 0.001}}, pose: [5.299, 0.537]}   # STL in mm
