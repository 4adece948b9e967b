gb_add_package(NAME io
  SOURCES
    src/ChainOutputObserver.cpp
    src/RunSummary.cpp
  DEPENDS grainbridge::core)
