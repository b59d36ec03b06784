# Test tiers: unit (no GL, no files of the user), GL (headless EGL; llvmpipe in CI), end-to-end
# (the phasecast command on real data in PHASECAST_DATA_DIR, the viewer under Xvfb).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(phasecast_test_support INTERFACE)
target_include_directories(phasecast_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(phasecast_test_support INTERFACE PHASECAST_TEST_DATA_DIR="${PHASECAST_DATA_DIR}")
target_link_libraries(phasecast_test_support INTERFACE GTest::gtest GTest::gtest_main)

# Each tier lives in its own folder with its own CMakeLists.txt.
foreach(tier fusion render bench io scene apps batch viewer annotations crosscheck)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/CMakeLists.txt)
    add_subdirectory(${tier})
  endif()
endforeach()

# libFuzzer targets (only with PHASECAST_FUZZ=ON and clang; scripts/fuzz.sh).
add_subdirectory(fuzz)
