# A valid scene, then a second YAML document: refused at the line where the second one starts
# (it used to be ignored silently; see physics/fuzz/README.md, "Known gaps").
length_unit: mm
robot: {radius: 10, mass: 1, start: [-50, 0]}
goal: {position: [50, 0], radius: 10}
bodies: []
---
bodies:
  - {name: lost, shape: box, size: [20, 20, 20], pose: [0, 50, 0], mass: 0.5, category: free}
