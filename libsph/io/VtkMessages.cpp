#include "io/VtkMessages.hpp"

namespace sph {

std::string firstVtkError(const std::string& text) {
    const std::size_t at = text.find("ERROR");
    if (at == std::string::npos) return "";
    const std::size_t next = text.find('\n', at);
    if (next == std::string::npos) return text.substr(at);
    std::string line = text.substr(next + 1, text.find('\n', next + 1) - next - 1);
    if (const std::size_t colon = line.find("): "); colon != std::string::npos)
        line = line.substr(colon + 3);
    return line;
}

VtkMessages::VtkMessages()
    : previous_(vtkOutputWindow::GetInstance()),
      verbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(messages_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessages::~VtkMessages() {
    vtkLogger::SetStderrVerbosity(verbosity_);
    vtkOutputWindow::SetInstance(previous_);
}

} // namespace sph
