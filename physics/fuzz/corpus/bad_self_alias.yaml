length_unit: &a [*a]
