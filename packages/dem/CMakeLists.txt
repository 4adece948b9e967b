gb_add_package(NAME dem DEPENDS grainbridge::core)
