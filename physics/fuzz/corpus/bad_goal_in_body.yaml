# Malformed on purpose: the goal lies inside a fixed body.
# expect-field: goal.position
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
    shape: box
    size: [20, 20, 20]
    pose: [50, 0, 0]
    category: fixed
