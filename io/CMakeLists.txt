# io: files <-> fusion objects. VTK readers, OpenCV for pictures and video, zlib.
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage IOXML CommonCore CommonDataModel)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(ZLIB REQUIRED)

add_library(phasecast_io STATIC
  AcdcInfo.cpp
  AtomicFile.cpp
  NiftiHeaderCheck.cpp
  NiftiReader.cpp
  NiftiWriter.cpp
  PngWriter.cpp
  VolumeReader.cpp
  VtkErrorGuard.cpp
)
target_include_directories(phasecast_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phasecast_io PUBLIC phasecast_fusion PRIVATE ${VTK_LIBRARIES} ${OpenCV_LIBS} ZLIB::ZLIB)
