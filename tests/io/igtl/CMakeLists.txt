# Live input tests (OpenIGTLink over loopback, 127.0.0.1 only, ports chosen at run time): the
# codec on every message type, faults, recording, and real peers: the OpenIGTLink example
# programs of Debian's openigtlink-examples, built here from their sources, send to phasecast
# and receive from `phasecast replay`.
add_executable(phasecast_igtl_tests IgtlMessageTest.cpp IgtlFaultTest.cpp RecordingTest.cpp IgtlPeersTest.cpp LiveRoundTripTest.cpp LiveEcgTest.cpp LiveTextureRingTest.cpp)
target_link_libraries(phasecast_igtl_tests PRIVATE phasecast_igtl phasecast_io phasecast_render phasecast_test_support)
target_compile_definitions(phasecast_igtl_tests PRIVATE PHASECAST_BINARY="$<TARGET_FILE:phasecast>")
add_dependencies(phasecast_igtl_tests phasecast)

find_package(OpenIGTLink REQUIRED NO_MODULE)
set(IGTL_EXAMPLES /usr/share/doc/openigtlink-examples/examples)
set(IGTL_PEERS ImagerServer=Imager/ImagerServer.cxx TrackerServer=Tracker/TrackerServer.cxx ReceiveClient=Receiver/ReceiveClient.cxx)
foreach(peer IN LISTS IGTL_PEERS)
  string(REPLACE "=" ";" parts "${peer}")
  list(GET parts 0 name)
  list(GET parts 1 source)
  if(EXISTS ${IGTL_EXAMPLES}/${source})
    add_executable(igtl_example_${name} ${IGTL_EXAMPLES}/${source})
    target_include_directories(igtl_example_${name} SYSTEM PRIVATE ${OpenIGTLink_INCLUDE_DIRS})
    target_link_directories(igtl_example_${name} PRIVATE ${OpenIGTLink_LIBRARY_DIRS})
    target_link_libraries(igtl_example_${name} PRIVATE ${OpenIGTLink_LIBRARIES} Threads::Threads)
    # Their code, as shipped: no warnings of ours, no sanitizers (they are peers, not under test).
    target_compile_options(igtl_example_${name} PRIVATE -w -fno-sanitize=all)
    target_link_options(igtl_example_${name} PRIVATE -fno-sanitize=all)
    set_target_properties(igtl_example_${name} PROPERTIES PHASECAST_UNSANITIZED ON)
    target_compile_definitions(phasecast_igtl_tests PRIVATE IGTL_EXAMPLE_${name}="$<TARGET_FILE:igtl_example_${name}>")
    add_dependencies(phasecast_igtl_tests igtl_example_${name})
  else()
    message(STATUS "phasecast: ${IGTL_EXAMPLES}/${source} absent (openigtlink-examples): its peer test is skipped")
  endif()
endforeach()
target_compile_definitions(phasecast_igtl_tests PRIVATE IGTL_EXAMPLE_IMAGES="${IGTL_EXAMPLES}/Imager/img")
gtest_discover_tests(phasecast_igtl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS live)
