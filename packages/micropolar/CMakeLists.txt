gb_add_package(NAME micropolar
  SOURCES
    src/BeamCrossSection.cpp
    src/BeamMesh.cpp
    src/MicropolarBeamElement.cpp
    src/MicropolarBeamModel.cpp
    src/MicropolarMaterial.cpp
  DEPENDS grainbridge::core)
