# Scene tier: scene files, landmark registration and simulated ultrasound with ground truth.
# No GL; the phantom-scene tests write NIfTI files into a scratch folder and read them back.
file(GLOB PHASECAST_SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(phasecast_scene_tests ${PHASECAST_SCENE_TEST_SOURCES})
target_link_libraries(phasecast_scene_tests PRIVATE phasecast_io phasecast_fusion phasecast_test_support)
gtest_discover_tests(phasecast_scene_tests DISCOVERY_TIMEOUT 60)
