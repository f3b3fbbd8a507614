#pragma once
// How the arrays of each VTK/*.vtp are stored: controlDict's `vtkFormat` (see VtkOutput.h and
// docs/caseReference.md).

#include <string>
#include <vector>

namespace tfsph {

/// How the arrays of a .vtp are stored (controlDict's `vtkFormat`).
enum class VtkFormat { binary, appended };

/// `name` as controlDict spells it ("binary", "appended"), and back (an unknown name is a
/// std::invalid_argument; Case validates the key with its file and line first).
std::string vtkFormatName(VtkFormat format);
VtkFormat vtkFormatFromName(const std::string& name);
/// The names controlDict's `vtkFormat` accepts.
std::vector<std::string> vtkFormatNames();

} // namespace tfsph
