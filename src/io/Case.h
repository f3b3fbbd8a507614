#pragma once
// A case directory, OpenFOAM style with YAML syntax:
//   system/controlDict, system/sphSchemes,
//   constant/phaseProperties, constant/geometry, constant/boundaryConditions.
// Reading a case loads the plugin libraries named in controlDict's `libs` first, so that
// their models are selectable by name in the other dictionaries.

#include "core/Dictionary.h"
#include "core/Plugin.h"
#include "io/VtkFormat.h"

#include <string>
#include <vector>

namespace tfsph {

class Case {
public:
    /// Reads and parses every dictionary of `dir` (missing or malformed files are errors).
    explicit Case(const std::string& dir);

    const std::string& dir() const { return dir_; }
    /// The case name: the directory's name, used for VTK/<name>.pvd.
    const std::string& name() const { return name_; }
    int dimension() const { return dimension_; }
    /// controlDict's `vtkFormat`: how the solver writes the arrays of its .vtp files.
    VtkFormat vtkFormat() const { return vtkFormat_; }

    const Dictionary& controlDict() const { return controlDict_; }
    const Dictionary& sphSchemes() const { return sphSchemes_; }
    const Dictionary& phaseProperties() const { return phaseProperties_; }
    const Dictionary& geometry() const { return geometry_; }
    const Dictionary& boundaryConditions() const { return boundaryConditions_; }
    const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

    /// Every key of every dictionary must have been read by now (typos are errors).
    void checkAllKeysUsed() const;
    std::string path(const std::string& rel) const;

private:
    Dictionary load(const std::string& rel, const std::string& defaultsName) const;

    std::string dir_, name_;
    Dictionary controlDict_, sphSchemes_, phaseProperties_, geometry_, boundaryConditions_;
    std::vector<LoadedPlugin> plugins_;
    int dimension_ = 2;
    VtkFormat vtkFormat_ = VtkFormat::binary;
};

} // namespace tfsph
