# Test tiers: unit (no GL, no files of the user), GL (headless EGL; llvmpipe in CI), end-to-end
# (the phasecast command on real data in PHASECAST_DATA_DIR, the viewer under Xvfb).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(phasecast_test_support INTERFACE)
target_include_directories(phasecast_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(phasecast_test_support INTERFACE PHASECAST_TEST_DATA_DIR="${PHASECAST_DATA_DIR}")
target_link_libraries(phasecast_test_support INTERFACE GTest::gtest GTest::gtest_main)

# Labels of the tests gtest_discover_tests finds in `target`, several allowed. Its PROPERTIES
# option cannot carry a list: "LABELS a;b" is flattened on the way into the generated script,
# and only `a` is kept (CMake 3.25), so `ctest -L b` finds nothing. The GoogleTest module's
# documented way for anything finer: a CTest script in TEST_INCLUDE_FILES, read after the
# discovered tests are added, sets the property on the list it is given in <target>_TESTS
# (empty before the target is built, hence the guard).
function(phasecast_test_labels target)
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${script}"
    "if(${target}_TESTS)\n"
    "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${ARGN}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

# Hermetic per-user caches: every ctest run starts with its own empty Mesa shader cache and an
# empty XDG cache (phasecast's own ~/.cache/phasecast, fontconfig's), so that a run sees what a
# fresh machine sees whatever earlier runs left in the user's home (issue 25: a warm
# ~/.cache/mesa_shader_cache hid a failure of the sanitized suite that a new machine met).
# ctest reads CTestCustom.cmake from the top of the build tree once at the start of every run
# (`ctest`, `ctest -R ...`, scripts/test.sh, scripts/sanitize.sh alike); the environment it sets
# there is inherited by every test and every process a test starts, gtest-discovered or not.
set(PHASECAST_TEST_CACHES "${CMAKE_BINARY_DIR}/test-caches")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/CTestCustom.cmake.in ${CMAKE_BINARY_DIR}/CTestCustom.cmake @ONLY)

# A test that calls GTEST_SKIP() (its real data absent) reports itself Skipped in ctest:
# gtest_discover_tests gives every test it finds SKIP_REGULAR_EXPRESSION on gtest's
# "[  SKIPPED ]" line (CMake's GoogleTestAddTests.cmake), so nothing more is set here.
# `PHASECAST_DATA_DIR=/nowhere ctest -R RealData` lists them as Skipped.

# Each tier lives in its own folder with its own CMakeLists.txt.
foreach(tier fusion render bench io scene apps batch viewer annotations crosscheck sanitize)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/CMakeLists.txt)
    add_subdirectory(${tier})
  endif()
endforeach()

# libFuzzer targets (only with PHASECAST_FUZZ=ON and clang; scripts/fuzz.sh).
add_subdirectory(fuzz)
