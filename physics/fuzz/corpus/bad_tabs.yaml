length_unit:	mm
	robot: 1
