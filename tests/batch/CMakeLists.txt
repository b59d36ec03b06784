# phasecast batch: the manifest, shard and phase-selection units (no GL), the command end to end
# on the real ACDC data (determinism, a broken item, resume after a kill), and a real
# single-node SLURM running a job array (skips when SLURM or the data are absent).
add_executable(phasecast_batch_tests CohortTest.cpp ShardTest.cpp PhaseSelectionTest.cpp SummaryTest.cpp DoneRecordTest.cpp RenderSlotTest.cpp)
target_link_libraries(phasecast_batch_tests PRIVATE phasecast_app phasecast_test_support)
gtest_discover_tests(phasecast_batch_tests DISCOVERY_TIMEOUT 60)

add_executable(phasecast_batch_e2e_tests BatchCommandTest.cpp ResumeTest.cpp ItemFolderTest.cpp)
target_link_libraries(phasecast_batch_e2e_tests PRIVATE phasecast_app phasecast_test_support)
target_compile_definitions(phasecast_batch_e2e_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_batch_e2e_tests phasecast)
gtest_discover_tests(phasecast_batch_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)

# Exit 77 = skipped (no SLURM packages or no ACDC data); the script stops its daemons by PID.
add_test(NAME BatchSlurm.ArrayJobOverAcdcCohort
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:phasecast> ${PHASECAST_DATA_DIR})
phasecast_timeout(slurm_timeout 150)
set_tests_properties(BatchSlurm.ArrayJobOverAcdcCohort PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${slurm_timeout} LABELS "e2e;slurm")
