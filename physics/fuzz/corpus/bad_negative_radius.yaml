# Malformed on purpose: a prism with a negative circumradius.
# expect-field: bodies[box1].circumradius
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
    shape: triangular_prism
    pose: [0, 50, 0]
    category: fixed
    circumradius: -20
    height: 20
