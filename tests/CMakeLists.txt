# Unit tests beside each package (tests/<package>/), regression tests that run the real driver on
# input decks (tests/driver/), and shared test helpers (tests/common/).
add_library(grainbridge_test_main STATIC common/TestMain.cpp)
target_link_libraries(grainbridge_test_main PUBLIC GTest::gtest grainbridge::trilinos)
target_include_directories(grainbridge_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

add_subdirectory(core)
add_subdirectory(state)
add_subdirectory(dem)
add_subdirectory(micropolar)
add_subdirectory(coupling)
add_subdirectory(solvers)
add_subdirectory(io)
add_subdirectory(driver)
