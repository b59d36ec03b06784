# Checks of the sanitized build itself (only with -DPHASECAST_SANITIZE=ON, scripts/sanitize.sh):
# that a leak in our code is still reported after the suppressions and the Mesa settings of
# cmake/sanitizers/, and that GL work from a clean machine state (an empty home: no shader
# cache, no fontconfig cache) reports nothing.
if(NOT PHASECAST_SANITIZE)
  return()
endif()
add_executable(phasecast_leak_canary LeakCanary.cpp)
target_link_libraries(phasecast_leak_canary PRIVATE phasecast_render)
add_test(NAME Sanitizer.LeakInOurCodeIsReported
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/leak_check.sh $<TARGET_FILE:phasecast_leak_canary> leak)
add_test(NAME Sanitizer.GlFromEmptyHomeIsClean
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/leak_check.sh $<TARGET_FILE:phasecast_leak_canary> clean)
set_tests_properties(Sanitizer.LeakInOurCodeIsReported Sanitizer.GlFromEmptyHomeIsClean PROPERTIES LABELS "sanitize;gl")
