# One library per physics or infrastructure module, in dependency order.
add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(micropolar)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(solvers)
