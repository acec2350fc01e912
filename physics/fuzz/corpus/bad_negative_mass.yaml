# Malformed on purpose: a movable body of negative mass.
# expect-field: bodies[box1].mass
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
    pose: [0, 50, 0]
    mass: -0.5
    category: free
