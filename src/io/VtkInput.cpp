#include "io/VtkInput.h"

#include "core/Error.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <array>
#include <filesystem>
#include <memory>

namespace tfsph {

VtpData readVtp(const std::string& path) {
    if (!std::filesystem::exists(path)) runError("{}: no such VTK file", path);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (!poly || reader->GetErrorCode() != 0) runError("{}: VTK could not read the file", path);
    VtpData out;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
        std::array<double, 3> p;
        poly->GetPoint(i, p.data());
        out.points.push_back(p);
    }
    vtkPointData* pd = poly->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkDataArray* arr = pd->GetArray(a);
        if (!arr) continue;
        const int nc = arr->GetNumberOfComponents();
        std::vector<double> values;
        values.reserve(static_cast<std::size_t>(arr->GetNumberOfTuples() * nc));
        for (vtkIdType t = 0; t < arr->GetNumberOfTuples(); ++t)
            for (int c = 0; c < nc; ++c) values.push_back(arr->GetComponent(t, c));
        out.arrays[arr->GetName()] = {nc, std::move(values)};
    }
    return out;
}

std::vector<PvdEntry> readPvd(const std::string& path) {
    std::unique_ptr<vtkXMLDataElement, void (*)(vtkXMLDataElement*)> root(
        vtkXMLUtilities::ReadElementFromFile(path.c_str()), [](vtkXMLDataElement* e) {
            if (e) e->Delete();
        });
    if (!root) runError("{}: cannot read the .pvd collection", path);
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) runError("{}: no <Collection> element", path);
    std::vector<PvdEntry> out;
    for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
        vtkXMLDataElement* e = collection->GetNestedElement(k);
        double t = 0;
        e->GetScalarAttribute("timestep", t);
        const char* name = e->GetAttribute("name");
        const char* file = e->GetAttribute("file");
        if (!file) runError("{}: DataSet {} has no file attribute", path, k);
        out.push_back({t, name ? name : "", file});
    }
    return out;
}

} // namespace tfsph
