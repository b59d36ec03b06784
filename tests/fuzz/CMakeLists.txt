# libFuzzer targets for every hand-written parser in io/ (headers of MetaImage, NRRD, PLUS
# fields, ITK transforms, matrix text, ACDC Info.cfg, the NIfTI header check, WFDB records and annotations), and the readers
# of files a user hands over whole: Slicer markups (point lists; lines and angles), DICOMDIR, batch cohort manifests. Built only with
# PHASECAST_FUZZ=ON and clang; scripts/fuzz.sh builds them in build-fuzz/ and runs each for a
# bounded time on the seeds in seeds/.
option(PHASECAST_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT PHASECAST_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "PHASECAST_FUZZ needs clang (found ${CMAKE_CXX_COMPILER_ID}); fuzz targets skipped")
  return()
endif()

# The one list of fuzz targets: scripts/fuzz.sh builds fuzz_all and runs what targets.txt names.
set(PHASECAST_FUZZ_TARGETS MetaHeader NrrdHeader ItkTransform MatrixText AcdcInfo NiftiHeader LandmarkFile MniTagFile
                           DicomPreflight WfdbRecord WfdbAnnotations SlicerMarkups MeasurementMarkups DicomDir Cohort)
list(JOIN PHASECAST_FUZZ_TARGETS "\n" fuzzTargetLines)
file(WRITE ${CMAKE_BINARY_DIR}/tests/fuzz/targets.txt "${fuzzTargetLines}\n")
add_custom_target(fuzz_all)
foreach(target IN LISTS PHASECAST_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_LIST_DIR}/${target}Fuzz.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE phasecast_io phasecast_fusion)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
  add_dependencies(fuzz_all fuzz_${target})
endforeach()
# The cohort manifest reader lives in apps/batch; its three files need only io and fusion.
target_sources(fuzz_Cohort PRIVATE ${PROJECT_SOURCE_DIR}/apps/batch/Cohort.cpp ${PROJECT_SOURCE_DIR}/apps/batch/CsvTable.cpp
                                   ${PROJECT_SOURCE_DIR}/apps/Options.cpp)
target_include_directories(fuzz_Cohort PRIVATE ${PROJECT_SOURCE_DIR}/apps)
