# io/igtl: live input and output over OpenIGTLink (protocol 2) through Debian's libopenigtlink-dev
# (OpenIGTLink 1.11): decoding with every size bounded, producer threads with bounded rings,
# a broadcasting server for `phasecast replay`, and tracked frames for recording as PLUS files.
find_package(OpenIGTLink REQUIRED NO_MODULE)
add_library(phasecast_igtl STATIC
  IgtlBroadcaster.cpp
  IgtlReceive.cpp
  IgtlReceiver.cpp
  IgtlSend.cpp
  LiveEcg.cpp
  LiveMessage.cpp
  TrackedFrameAssembler.cpp
)
target_include_directories(phasecast_igtl PUBLIC ${PROJECT_SOURCE_DIR})
# The library's headers are not ours to warn about (tests pack messages with it too).
target_include_directories(phasecast_igtl SYSTEM PUBLIC ${OpenIGTLink_INCLUDE_DIRS})
target_link_directories(phasecast_igtl PUBLIC ${OpenIGTLink_LIBRARY_DIRS})
target_link_libraries(phasecast_igtl PUBLIC phasecast_io phasecast_fusion Threads::Threads PRIVATE ${OpenIGTLink_LIBRARIES})
