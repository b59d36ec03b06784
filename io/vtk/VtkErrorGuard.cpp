#include "io/vtk/VtkErrorGuard.h"

namespace phasecast::io {

class VtkErrorGuard::Observer : public vtkCommand {
public:
    static Observer* New() { return new Observer; }
    void Execute(vtkObject*, unsigned long event, void* data) override {
        if (event != vtkCommand::ErrorEvent) return;  // warnings are swallowed, not fatal
        if (first.empty() && data) first = static_cast<const char*>(data);
        failed = true;
    }
    bool failed = false;
    std::string first;
};

VtkErrorGuard::VtkErrorGuard(vtkObject* watched) : watched_(watched), observer_(vtkSmartPointer<Observer>::New()) {
    errorTag_ = watched_->AddObserver(vtkCommand::ErrorEvent, observer_);
    warningTag_ = watched_->AddObserver(vtkCommand::WarningEvent, observer_);
}

VtkErrorGuard::~VtkErrorGuard() {
    watched_->RemoveObserver(errorTag_);
    watched_->RemoveObserver(warningTag_);
}

bool VtkErrorGuard::failed() const { return observer_->failed; }

std::string VtkErrorGuard::message() const {
    std::string m = observer_->first;
    // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): "; keep the last line.
    const auto pos = m.find_last_of('\n', m.size() > 1 ? m.size() - 2 : 0);
    if (pos != std::string::npos && pos + 1 < m.size()) m = m.substr(pos + 1);
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    const auto colon = m.find("): ");
    if (colon != std::string::npos) m = m.substr(colon + 3);
    return m.empty() ? "the reader reported an error" : m;
}

}  // namespace phasecast::io
