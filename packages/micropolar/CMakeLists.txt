gb_add_package(NAME micropolar DEPENDS grainbridge::core)
