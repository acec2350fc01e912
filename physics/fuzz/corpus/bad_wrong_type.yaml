# Malformed on purpose: the robot's radius is not a number.
# expect-field: robot.radius
length_unit: mm
robot:
  radius: ten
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
    mass: 0.5
    category: free
