#pragma once
// VTK's error output, caught: while a VtkMessages lives, VTK's messages go to a string instead
// of the terminal (its error output is a dozen lines of pipeline log), so that sphFoam reports
// the first error in its own one-line message.

#include <string>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>

namespace sph {

/// The first error in VTK's output text, without the object's address: "Error parsing XML in
/// stream at line 3, column 10, byte index 72: unclosed token".
std::string firstVtkError(const std::string& text);

class VtkMessages {
public:
    VtkMessages();
    ~VtkMessages();
    VtkMessages(const VtkMessages&) = delete;
    VtkMessages& operator=(const VtkMessages&) = delete;
    std::string firstError() const { return firstVtkError(messages_->GetOutput()); }

private:
    vtkNew<vtkStringOutputWindow> messages_;
    vtkSmartPointer<vtkOutputWindow> previous_;
    vtkLogger::Verbosity verbosity_;
};

} // namespace sph
