# Malformed on purpose: the goal has no radius.
# expect-field: goal.radius
length_unit: mm
robot:
  radius: 10
  mass: 1
  start: [-50, 0]
goal:
  position: [50, 0]
bodies:
  - name: box1
    shape: box
    size: [20, 20, 20]
    pose: [0, 50, 0]
    mass: 0.5
    category: free
