# Anchors and aliases: yaml-cpp shares the aliased nodes.
length_unit: mm
robot: {radius: 10, mass: 1, start: &p [-50, 0]}
goal: {position: [50, 0], radius: 10}
bodies:
  - &cube {name: a, shape: box, size: &s [20, 20, 20], pose: [0, 50, 0], mass: 0.5, category: free}
  - {name: b, shape: box, size: *s, pose: [0, -50, 0], mass: 0.5, category: free}
