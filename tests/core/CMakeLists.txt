gb_add_unit_test(NAME core_test SOURCES CoreTest.cpp DEPENDS grainbridge::core MPI_RANKS 1 2)
gb_add_unit_test(NAME strict_xml_scene_reader_test SOURCES StrictXmlSceneReaderTest.cpp DEPENDS grainbridge::core)
gb_add_unit_test(NAME core_allocator_policy_test SOURCES AllocatorPolicyTest.cpp DEPENDS grainbridge::core)
