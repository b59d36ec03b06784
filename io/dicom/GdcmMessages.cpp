#include "io/dicom/GdcmMessages.h"

#include <gdcmTrace.h>

#include <sstream>

namespace phasecast::io {

GdcmMessages::GdcmMessages()
    : stream_(std::make_unique<std::ostringstream>()),
      previousDebug_(&gdcm::Trace::GetDebugStream()),
      previousWarning_(&gdcm::Trace::GetWarningStream()),
      previousError_(&gdcm::Trace::GetErrorStream()) {
    gdcm::Trace::SetStream(*stream_);
}

GdcmMessages::~GdcmMessages() {
    gdcm::Trace::SetDebugStream(*previousDebug_);
    gdcm::Trace::SetWarningStream(*previousWarning_);
    gdcm::Trace::SetErrorStream(*previousError_);
}

std::string GdcmMessages::summary() const {
    // GDCM writes "Error: In <file>, line <n>, function <sig>\n<message>\n\n".
    std::istringstream in(stream_->str());
    std::string line, firstWarning, firstError;
    bool nextIsError = false, nextIsWarning = false;
    while (std::getline(in, line)) {
        if (line.rfind("Error:", 0) == 0) { nextIsError = true; continue; }
        if (line.rfind("Warning:", 0) == 0) { nextIsWarning = true; continue; }
        if (line.empty()) continue;
        if (nextIsError && firstError.empty()) firstError = line;
        if (nextIsWarning && firstWarning.empty()) firstWarning = line;
        nextIsError = nextIsWarning = false;
    }
    return firstError.empty() ? firstWarning : firstError;
}

}  // namespace phasecast::io
