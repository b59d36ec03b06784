# End-to-end tier: the phasecast command itself, on generated files and on the real data.
add_executable(phasecast_e2e_tests
  CommandTest.cpp
  AcdcRenderTest.cpp
  BadInputTest.cpp
  AlignmentTest.cpp
  LeftHandedGridTest.cpp
  ExportRoundTripTest.cpp
)
target_link_libraries(phasecast_e2e_tests PRIVATE phasecast_io phasecast_render phasecast_reference phasecast_test_support)
target_compile_definitions(phasecast_e2e_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_e2e_tests phasecast)
gtest_discover_tests(phasecast_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)
