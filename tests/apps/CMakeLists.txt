# End-to-end tier: the phasecast command itself, on generated files and on the real data.
add_executable(phasecast_e2e_tests
  CommandTest.cpp
  AcdcRenderTest.cpp
  BadInputTest.cpp
  AlignmentTest.cpp
  PlaneViewAcdcTest.cpp
  RenderViewsTest.cpp
  AcdcShadingTest.cpp
  RegisterCommandTest.cpp
  LeftHandedGridTest.cpp
  ExportRoundTripTest.cpp
  AcdcSkippingTest.cpp
  NiftiVersionOptionTest.cpp
  DefaultViewRealDataTest.cpp
  RealEchoCommandTest.cpp
  LoggingTest.cpp
  BaselineTest.cpp
  MeasurementCommandTest.cpp
)
target_link_libraries(phasecast_e2e_tests PRIVATE phasecast_io phasecast_render phasecast_reference phasecast_annotations phasecast_test_support)
target_compile_definitions(phasecast_e2e_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>"
                           PHASECAST_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines")
add_dependencies(phasecast_e2e_tests phasecast)
gtest_discover_tests(phasecast_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)

# Fault injection (issue 10): a full disk through an LD_PRELOAD shim (containers rarely let a
# test mount a tmpfs), file size limits, signals, permissions, links; inputs and resource bounds.
add_library(phasecast_write_failure_shim SHARED WriteFailureShim.c)
target_link_libraries(phasecast_write_failure_shim PRIVATE ${CMAKE_DL_LIBS})
# Never sanitized: it is preloaded into every process the test starts (sh included), most of
# which have no sanitizer runtime to resolve its instrumentation against.
target_compile_options(phasecast_write_failure_shim PRIVATE -fno-sanitize=all)
target_link_options(phasecast_write_failure_shim PRIVATE -fno-sanitize=all)
add_executable(phasecast_fault_tests SafeOutputTest.cpp InputBoundsTest.cpp)
target_link_libraries(phasecast_fault_tests PRIVATE phasecast_io phasecast_test_support)
target_compile_definitions(phasecast_fault_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>"
                           PHASECAST_WRITE_FAILURE_SHIM="$<TARGET_FILE:phasecast_write_failure_shim>")
add_dependencies(phasecast_fault_tests phasecast phasecast_write_failure_shim)
gtest_discover_tests(phasecast_fault_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)

# Progressive loading (issue 10): event order, pictures equal to the resident ones, peak RSS of
# `phasecast render` against a tiny file's.
find_package(ZLIB REQUIRED)
add_executable(phasecast_progressive_tests ProgressiveLoadTest.cpp)
target_link_libraries(phasecast_progressive_tests PRIVATE phasecast_app phasecast_test_support ZLIB::ZLIB)
target_compile_definitions(phasecast_progressive_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_progressive_tests phasecast)
gtest_discover_tests(phasecast_progressive_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)
