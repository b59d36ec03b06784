# io tests: every reader and writer, on files written here with known geometry, on the real
# data in PHASECAST_DATA_DIR (skipped when absent), and on a generated corpus of broken files.
# Every .cpp in this folder belongs to the one executable (other io helpers drop theirs here).
find_package(ZLIB REQUIRED)
file(GLOB PHASECAST_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(phasecast_io_tests ${PHASECAST_IO_TEST_SOURCES})
target_link_libraries(phasecast_io_tests PRIVATE phasecast_io phasecast_fusion phasecast_test_support ZLIB::ZLIB)
# Hand-made fixtures kept with the tests (a traced fan).
target_compile_definitions(phasecast_io_tests PRIVATE PHASECAST_IO_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
gtest_discover_tests(phasecast_io_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(igtl)
