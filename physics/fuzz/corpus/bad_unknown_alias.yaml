length_unit: *nowhere
