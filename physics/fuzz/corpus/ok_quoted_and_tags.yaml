%YAML 1.2
---
"length_unit": !!str mm
robot:
  radius: !!float 10
  mass: 1
  start: ['-50', +0.0]
goal: {position: [5.0e1, 0], radius: 1e1}
world: {solver_iterations: 0x10}
bodies:
  - name: "b\u00e9" 
    shape: box
    size: [20, 20, 20]
    pose: [0, 50, 0]
    category: fixed
...
