# Cross-checks against independent implementations (nibabel, pydicom): Python scripts that write
# or read files with those libraries and compare `phasecast info --json` with what they say.
# Each exits 77 (skipped, with a message) when its Python package is absent.
# Debian's python3-nibabel / python3-pydicom install for the system interpreter, which a pyenv
# or virtualenv python3 earlier on PATH would not see: /usr/bin/python3 first.
find_program(PHASECAST_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PHASECAST_SYSTEM_PYTHON NAMES python3)
if(NOT PHASECAST_SYSTEM_PYTHON)
  message(STATUS "python3 not found: the nibabel/pydicom cross-checks are not registered")
  return()
endif()
add_test(NAME CrossCheck.nibabel
         COMMAND ${PHASECAST_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/nibabel_crosscheck.py $<TARGET_FILE:phasecast>)
# The real DICOM files in PHASECAST_DATA_DIR are checked too when they are there.
add_test(NAME CrossCheck.pydicom
         COMMAND ${PHASECAST_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pydicom_crosscheck.py $<TARGET_FILE:phasecast> ${PHASECAST_DATA_DIR})
phasecast_timeout(crosscheck_timeout 120)
set_tests_properties(CrossCheck.nibabel CrossCheck.pydicom PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${crosscheck_timeout} LABELS crosscheck)
