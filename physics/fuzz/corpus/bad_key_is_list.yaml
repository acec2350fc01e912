[a, b]: 1
length_unit: mm
