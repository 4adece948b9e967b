gb_add_package(NAME coupling DEPENDS grainbridge::core grainbridge::dem grainbridge::micropolar LAPACK::LAPACK)
