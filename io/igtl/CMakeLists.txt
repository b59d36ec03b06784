# io/igtl: live input and output over OpenIGTLink (protocol 2) through Debian's libopenigtlink-dev
# (OpenIGTLink 1.11): decoding with every size bounded, producer threads with bounded rings,
# a broadcasting server for `phasecast replay`, and tracked frames for recording as PLUS files.
find_package(OpenIGTLink REQUIRED NO_MODULE)
# phasecast_igtl_stream: the stream itself (decoding, receiver, broadcaster, ECG) over fusion
# and the lean io (the igtl:// address parser lives there, for the scene reader), with no VTK, OpenCV or GDCM, so that the lean phasecast-gpu can time a live stream
# (`phasecast-gpu live`); phasecast_igtl adds the tracked frames recorded as PLUS files.
add_library(phasecast_igtl_stream STATIC
  IgtlBroadcaster.cpp
  IgtlReceive.cpp
  IgtlReceiver.cpp
  IgtlSend.cpp
  LiveEcg.cpp
  LiveMessage.cpp
)
target_include_directories(phasecast_igtl_stream PUBLIC ${PROJECT_SOURCE_DIR})
# The library's headers are not ours to warn about (tests pack messages with it too).
target_include_directories(phasecast_igtl_stream SYSTEM PUBLIC ${OpenIGTLink_INCLUDE_DIRS})
target_link_directories(phasecast_igtl_stream PUBLIC ${OpenIGTLink_LIBRARY_DIRS})
target_link_libraries(phasecast_igtl_stream PUBLIC phasecast_io_volumes phasecast_fusion Threads::Threads PRIVATE ${OpenIGTLink_LIBRARIES})
add_library(phasecast_igtl STATIC TrackedFrameAssembler.cpp)
target_link_libraries(phasecast_igtl PUBLIC phasecast_igtl_stream phasecast_io phasecast_fusion)
