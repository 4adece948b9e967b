gb_add_unit_test(NAME io_displacement_plot_test SOURCES DisplacementPlotTest.cpp DEPENDS grainbridge::io)
# the test compares the embedded gnuplot template with tools/displacement.gp
target_compile_definitions(io_displacement_plot_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
