length_unit: mm
robot: {radius: 10, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies: [box, [1, 2], ~]
