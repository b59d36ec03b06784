# The ASan + UBSan build (-DPHASECAST_SANITIZE=ON): every executable gets the sanitizer
# options of cmake/sanitizers/DefaultOptions.cpp compiled in (one place for them, with a
# dlclose that keeps libraries loaded for the leak check at exit), and test
# time limits given as TIMEOUT properties scale by PHASECAST_TIMEOUT_SCALE (sanitized code
# and the GL tests on llvmpipe under it run a few times slower).
if(PHASECAST_SANITIZE)
  set(PHASECAST_TIMEOUT_SCALE 4)
else()
  set(PHASECAST_TIMEOUT_SCALE 1)
endif()

# A test's time limit in seconds for this build: phasecast_timeout(OUT_VAR SECONDS).
function(phasecast_timeout out seconds)
  math(EXPR scaled "${seconds} * ${PHASECAST_TIMEOUT_SCALE}")
  set(${out} ${scaled} PARENT_SCOPE)
endfunction()

# Adds the sanitizer options to every executable defined in `dir` and below; called once at the
# end of the top-level CMakeLists.txt, when every target exists.
function(phasecast_add_sanitizer_options dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    # A program built without the sanitizers (PHASECAST_UNSANITIZED: a third-party peer of a
    # test, built from its shipped sources) gets no options object: it has no runtime to call.
    get_target_property(unsanitized ${t} PHASECAST_UNSANITIZED)
    if(type STREQUAL "EXECUTABLE" AND NOT unsanitized)
      target_sources(${t} PRIVATE $<TARGET_OBJECTS:phasecast_sanitizer_options>)
      # The no-op dlclose must be in the dynamic symbol table to take libc's place.
      target_link_options(${t} PRIVATE "LINKER:--export-dynamic-symbol=dlclose")
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    phasecast_add_sanitizer_options(${sub})
  endforeach()
endfunction()

if(PHASECAST_SANITIZE)
  add_library(phasecast_sanitizer_options OBJECT ${CMAKE_CURRENT_LIST_DIR}/sanitizers/DefaultOptions.cpp)
  target_compile_definitions(phasecast_sanitizer_options PRIVATE
    PHASECAST_LSAN_SUPPRESSIONS="${CMAKE_CURRENT_LIST_DIR}/sanitizers/lsan.supp")
endif()
