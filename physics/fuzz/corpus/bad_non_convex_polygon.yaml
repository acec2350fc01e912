# Malformed on purpose: an extruded polygon that is not convex.
# expect-field: bodies[box1].vertices
length_unit: mm
robot:
  radius: 10
  mass: 1
  start: [-50, 0]
goal:
  position: [50, 0]
  radius: 10
bodies:
  - name: box1
    shape: convex_polygon
    pose: [0, 50, 0]
    mass: 0.5
    category: free
    height: 20
    vertices: [[0, 0], [20, 0], [5, 5], [0, 20]]
