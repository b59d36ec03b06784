# Viewer tier: picking and script parsing without GL, the movie writer without GL, then the
# viewer itself under Xvfb (scripts/test.sh runs the suite under xvfb-run): its capture equals
# `phasecast render`, sessions round-trip, movies read back, scripted UI actions do what they say.
add_executable(phasecast_viewer_unit_tests
  RayPickTest.cpp
  ScriptTest.cpp
  MovieWriterTest.cpp
  LandmarkSessionTest.cpp
  LandmarkHistoryTest.cpp
  MeasurementHistoryTest.cpp
)
target_link_libraries(phasecast_viewer_unit_tests PRIVATE phasecast_app phasecast_io phasecast_test_support)
gtest_discover_tests(phasecast_viewer_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(phasecast_viewer_tests ViewerCommandTest.cpp ViewerLayoutTest.cpp RegisterViewerTest.cpp LandmarkViewerTest.cpp
  MeasurementViewerTest.cpp)
target_link_libraries(phasecast_viewer_tests PRIVATE phasecast_io phasecast_annotations phasecast_test_support)
target_compile_definitions(phasecast_viewer_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_viewer_tests phasecast)
gtest_discover_tests(phasecast_viewer_tests DISCOVERY_TIMEOUT 60)
phasecast_test_labels(phasecast_viewer_tests e2e viewer)
# Interactive adjustment (issue 11): drags, fan handles, the user's scale and R peaks.
target_sources(phasecast_viewer_tests PRIVATE AdjustViewerTest.cpp)
# A real echo on a real MR, and the landmark files of the field (issue 20).
target_sources(phasecast_viewer_tests PRIVATE EchoViewerTest.cpp)

# A soak of the viewer (issue 10): 2,000 frames of play, pause, step and layout switches under
# Xvfb, its own counters read through the script's `stats` (a minute at most on llvmpipe).
add_executable(phasecast_viewer_soak_tests ViewerSoakTest.cpp)
target_link_libraries(phasecast_viewer_soak_tests PRIVATE phasecast_io phasecast_test_support)
target_compile_definitions(phasecast_viewer_soak_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_viewer_soak_tests phasecast)
phasecast_timeout(soak_timeout 120)
gtest_discover_tests(phasecast_viewer_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${soak_timeout})
phasecast_test_labels(phasecast_viewer_soak_tests e2e viewer soak)

# The progressive open (issue 10): frame 0 shown while the other frames arrive, their progress on
# screen, then every phase as the resident load draws it. The reader is held at a point of the
# file by a preloaded shim until the test has read what the viewer drew (order, not timing).
add_library(phasecast_read_gate_shim SHARED ReadGateShim.c)
target_link_libraries(phasecast_read_gate_shim PRIVATE ${CMAKE_DL_LIBS})
# Never sanitized: it is preloaded into the shell and the viewer alike (see the write shim).
target_compile_options(phasecast_read_gate_shim PRIVATE -fno-sanitize=all)
target_link_options(phasecast_read_gate_shim PRIVATE -fno-sanitize=all)
find_package(ZLIB REQUIRED)
add_executable(phasecast_progressive_viewer_tests ProgressiveViewerTest.cpp)
target_link_libraries(phasecast_progressive_viewer_tests PRIVATE phasecast_io phasecast_test_support ZLIB::ZLIB)
target_compile_definitions(phasecast_progressive_viewer_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>"
                           PHASECAST_READ_GATE_SHIM="$<TARGET_FILE:phasecast_read_gate_shim>")
add_dependencies(phasecast_progressive_viewer_tests phasecast phasecast_read_gate_shim)
gtest_discover_tests(phasecast_progressive_viewer_tests DISCOVERY_TIMEOUT 60)
phasecast_test_labels(phasecast_progressive_viewer_tests e2e viewer)

# The live modality (issue 21): `phasecast replay` of a real PLUS sequence over loopback into the
# viewer's igtl:// plane, with --record; the ECG's phase (a few seconds each under Xvfb).
add_executable(phasecast_live_viewer_tests LiveViewerTest.cpp)
target_link_libraries(phasecast_live_viewer_tests PRIVATE phasecast_igtl phasecast_io phasecast_test_support)
target_compile_definitions(phasecast_live_viewer_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_live_viewer_tests phasecast)
gtest_discover_tests(phasecast_live_viewer_tests DISCOVERY_TIMEOUT 60)
phasecast_test_labels(phasecast_live_viewer_tests e2e viewer live)
