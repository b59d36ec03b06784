# io: files <-> fusion objects. VTK readers, GDCM for DICOM, OpenCV for pictures and video,
# zlib and libdeflate.
# Every .cpp in this folder belongs to the library (fuzz targets live in tests/fuzz).
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage IOXML CommonCore CommonDataModel)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

file(GLOB PHASECAST_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(phasecast_io STATIC ${PHASECAST_IO_SOURCES})
target_include_directories(phasecast_io PUBLIC ${PROJECT_SOURCE_DIR})
# shaders/bindings.glsl: the renderer's limits (PC_MAX_VOLUMES, PC_MAX_PLANES), checked when a
# scene file is parsed, before any source is read.
target_include_directories(phasecast_io PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(phasecast_io PUBLIC phasecast_fusion phasecast_output nlohmann_json::nlohmann_json
                      PRIVATE ${VTK_LIBRARIES} ${OpenCV_LIBS} ZLIB::ZLIB PkgConfig::LIBDEFLATE)

# DICOM through GDCM (Debian libgdcm-dev). Its config also declares the gdcm command-line tools,
# which need not be installed: we link only the libraries. GDCM and OpenCV headers are visible
# to users of phasecast_io (its tests write DICOM and video fixtures with them); render and
# fusion do not link phasecast_io.
set(GDCM_SKIP_USE_VTK ON)
find_package(GDCM REQUIRED)
target_link_libraries(phasecast_io PUBLIC gdcmMSFF)
target_include_directories(phasecast_io SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
