# Malformed on purpose: a second YAML document after the scene (it would be silently ignored).
# expect-field: (document)
# expect-line: 20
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
---
length_unit: cm
