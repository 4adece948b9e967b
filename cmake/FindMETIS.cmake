# FindMETIS
# ---------
# Finds the serial graph partitioner METIS (Debian package libmetis-dev) and defines the imported
# target METIS::METIS. Sets METIS_FOUND, METIS_INCLUDE_DIR, METIS_LIBRARY.
find_path(METIS_INCLUDE_DIR NAMES metis.h PATHS /usr/include NO_DEFAULT_PATH)
find_path(METIS_INCLUDE_DIR NAMES metis.h)
find_library(METIS_LIBRARY NAMES metis)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(METIS
  REQUIRED_VARS METIS_LIBRARY METIS_INCLUDE_DIR
  FAIL_MESSAGE "METIS not found: install the Debian package libmetis-dev (tools/dev install)")

if(METIS_FOUND AND NOT TARGET METIS::METIS)
  add_library(METIS::METIS UNKNOWN IMPORTED)
  set_target_properties(METIS::METIS PROPERTIES
    IMPORTED_LOCATION "${METIS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${METIS_INCLUDE_DIR}")
endif()
mark_as_advanced(METIS_INCLUDE_DIR METIS_LIBRARY)
