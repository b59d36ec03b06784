# The output module: every file phasecast writes goes through it (OutputFile.h). Plain POSIX and
# the standard library, so that the lean GPU binary (phasecast-gpu) can use it too.
add_library(phasecast_output STATIC OutputFile.cpp TemporaryFiles.cpp InputRegistry.cpp)
target_include_directories(phasecast_output PUBLIC ${PROJECT_SOURCE_DIR})
