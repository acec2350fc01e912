# Malformed on purpose: a propagation step that is not a whole number of ODE steps.
# expect-field: planning.propagation_step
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
  ode_step: 0.07
planning:
  propagation_step: 0.1
