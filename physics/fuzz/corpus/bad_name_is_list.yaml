length_unit: mm
robot: {radius: 10, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies:
  - {name: [a], shape: box, size: [1, 1, 1], pose: [0, 90, 0], category: fixed}
