// Collects what GDCM would print to stderr while one file is read: a failure can quote it in
// its InputError, a success stays quiet. GDCM's streams are process-wide, so readers must not
// run on several threads at once while one of these is alive.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

namespace phasecast::io {

class GdcmMessages {
public:
    GdcmMessages();
    ~GdcmMessages();
    GdcmMessages(const GdcmMessages&) = delete;
    GdcmMessages& operator=(const GdcmMessages&) = delete;

    // The first error (else warning) line GDCM wrote, without its source-file prefix; "" if none.
    std::string summary() const;

private:
    std::unique_ptr<std::ostringstream> stream_;
    std::ostream* previousDebug_;
    std::ostream* previousWarning_;
    std::ostream* previousError_;
};

}  // namespace phasecast::io
