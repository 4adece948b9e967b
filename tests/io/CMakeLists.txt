gb_add_unit_test(NAME io_displacement_plot_test SOURCES DisplacementPlotTest.cpp DEPENDS grainbridge::io)
# the test compares the embedded gnuplot template with tools/displacement.gp
target_compile_definitions(io_displacement_plot_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# VTK output read back with VTK's own reader. VTK (Debian's libvtk9-dev, installed by tools/dev)
# is linked into the test helpers only, never into the grainbridge libraries, which write the
# VTK XML by hand. vtk_output_check DIR checks the VTK files of a driver run against its tables
# (tests/driver/CMakeLists.txt).
find_package(VTK QUIET COMPONENTS IOXML CommonCore CommonDataModel)
gb_require(VTK_FOUND "VTK 9 (IOXML, CommonCore, CommonDataModel; for the VTK output tests)" "libvtk9-dev")
add_library(gb_vtk_read_back STATIC VtkReadBack.cpp)
target_link_libraries(gb_vtk_read_back PUBLIC VTK::IOXML VTK::CommonCore VTK::CommonDataModel Boost::headers)
target_include_directories(gb_vtk_read_back PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gb_vtk_read_back PRIVATE -Wall -Wextra)
gb_add_unit_test(NAME io_vtk_output_test SOURCES VtkOutputTest.cpp
                 DEPENDS grainbridge::io grainbridge::dem gb_vtk_read_back MPI_RANKS 1 2)
add_executable(vtk_output_check VtkOutputCheck.cpp)
target_link_libraries(vtk_output_check PRIVATE gb_vtk_read_back)
set_target_properties(vtk_output_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")
gb_add_unit_test(NAME io_energy_plot_test SOURCES EnergyPlotTest.cpp DEPENDS grainbridge::io)
target_compile_definitions(io_energy_plot_test PRIVATE GB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OutputFile and summary.json strings (issue 17): checked writes (/dev/full), links, atomic replace, UTF-8.
gb_add_unit_test(NAME io_output_file_test SOURCES OutputFileTest.cpp DEPENDS grainbridge::io)
# The tables' rows in writes of whole rows (issue 16, point 5).
gb_add_unit_test(NAME io_point_table_writer_test SOURCES PointTableWriterTest.cpp DEPENDS grainbridge::io)
gb_set_test_environment()
# The chain observer evaluates the model only at written steps (issue 16, point 2); the balance
# at them is the every-step one.
gb_add_unit_test(NAME io_output_cost_test SOURCES OutputCostTest.cpp
                 DEPENDS grainbridge::io grainbridge::dem grainbridge::solvers MPI_RANKS 1 2)
# A stop's checkpoint keeps the balance without the stop's extra sample (main 341d877).
gb_add_unit_test(NAME io_stop_checkpoint_test SOURCES StopCheckpointTest.cpp
                 DEPENDS grainbridge::io grainbridge::dem MPI_RANKS 1 2)
