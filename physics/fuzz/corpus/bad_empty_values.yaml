length_unit:
robot:
  radius:
  mass:
  start:
goal:
bodies:
