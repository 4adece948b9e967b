gb_add_package(NAME solvers DEPENDS grainbridge::core)
