length_unit: mm
world: {ode_step: 1.0e-300}
robot: {radius: 10, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies: []
planning: {propagation_step: 1.0e+300}
