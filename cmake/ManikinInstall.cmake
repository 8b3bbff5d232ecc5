install(TARGETS manikin manikin_static)
