// Collects the errors a VTK algorithm reports (instead of letting them print and leave a
// half-filled output) so that a reader can turn them into an InputError.
#pragma once

#include <vtkCommand.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>

namespace phasecast::io {

class VtkErrorGuard {
public:
    explicit VtkErrorGuard(vtkObject* watched);
    ~VtkErrorGuard();
    VtkErrorGuard(const VtkErrorGuard&) = delete;
    VtkErrorGuard& operator=(const VtkErrorGuard&) = delete;

    bool failed() const;
    std::string message() const;  // the first error, trimmed

private:
    class Observer;
    vtkObject* watched_;
    vtkSmartPointer<Observer> observer_;
    unsigned long errorTag_ = 0, warningTag_ = 0;
};

}  // namespace phasecast::io
