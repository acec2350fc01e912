# Malformed on purpose: the robot starts inside a body.
# expect-field: robot.start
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
    pose: [-45, 5, 0]
    mass: 0.5
    category: free
