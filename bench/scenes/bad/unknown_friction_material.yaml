# Malformed on purpose: friction given for a material no body has.
# expect-field: world.friction.pairs[0]
# expect-line: 22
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
    mass: 0.5
    category: free
world:
  friction:
    pairs:
      - between: [robot, rubber]
        mu: 0.5
