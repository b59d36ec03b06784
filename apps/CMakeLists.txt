# The phasecast command: viewer and subcommands (render, phantom, info, bench, ...).
find_package(glfw3 3.3 REQUIRED)
# SHA-256 of batch outputs (done.json) through OpenSSL's EVP (Debian libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# The log channel (apps/Log.h), compiled (Debian libspdlog-dev, with its external fmt).
find_package(spdlog REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB PHASECAST_APP_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/batch/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
# Everything but main.cpp goes into a library, so that end-to-end tests can call it too.
list(FILTER PHASECAST_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(phasecast_app STATIC ${PHASECAST_APP_SOURCES})
target_include_directories(phasecast_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(phasecast_app PUBLIC phasecast_io phasecast_igtl phasecast_render phasecast_annotations phasecast_bench glfw PkgConfig::IMGUI CLI11::CLI11 spdlog::spdlog
                      PRIVATE OpenSSL::Crypto)
target_compile_definitions(phasecast_app PUBLIC PHASECAST_VERSION="${PROJECT_VERSION}")

add_executable(phasecast main.cpp)
target_link_libraries(phasecast PRIVATE phasecast_app)
