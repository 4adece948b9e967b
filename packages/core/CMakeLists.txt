gb_add_package(NAME core DEPENDS grainbridge::trilinos)
