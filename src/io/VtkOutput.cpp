#include "io/VtkOutput.h"

#include "core/Checkpoint.h"
#include "core/Error.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tfsph {

namespace fs = std::filesystem;

namespace {
std::string temporaryName(const std::string& path) {
    fs::path p(path);
    return (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(getpid())))
        .string();
}

void commit(const std::string& tmp, const std::string& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) runError("cannot rename {} to {}: {}", tmp, path, ec.message());
}
/// A nine-component point array (ParaView shows it as a tensor with its invariants).
template <int D>
void addTensor(vtkPolyData& poly, const ParticleSet<D>& set, const TensorOutput& t) {
    const auto n = static_cast<vtkIdType>(set.size());
    std::array<const double*, 9> c{};
    for (int k = 0; k < 9; ++k)
        c[k] = t.components[k].empty() ? nullptr : set.scalar(t.components[k]).data();
    vtkNew<vtkDoubleArray> a;
    a->SetName(t.name.c_str());
    a->SetNumberOfComponents(9);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
        for (int k = 0; k < 9; ++k) a->SetComponent(i, k, c[k] ? c[k][i] : 0.0);
    poly.GetPointData()->AddArray(a);
}
} // namespace

std::string vtkFormatName(VtkFormat format) {
    return format == VtkFormat::appended ? "appended" : "binary";
}

VtkFormat vtkFormatFromName(const std::string& name) {
    if (name == "binary") return VtkFormat::binary;
    if (name == "appended") return VtkFormat::appended;
    throw std::invalid_argument(fmt::format("unknown VTK format '{}' (valid names: {})", name,
                                            fmt::join(vtkFormatNames(), ", ")));
}

std::vector<std::string> vtkFormatNames() {
    return {"binary", "appended"};
}

void writeFileAtomically(const std::string& path, const std::string& text) {
    std::string tmp = temporaryName(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) runError("cannot write {}", tmp);
    }
    commit(tmp, path);
}

template <int D>
void writeVtp(const std::string& path, const ParticleSet<D>& set,
              const std::vector<std::string>& scalars, const std::vector<std::string>& vectors,
              const std::vector<TensorOutput>& tensors, VtkFormat format) {
    const auto n = static_cast<vtkIdType>(set.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    const auto& x = set.position();
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3] = {0, 0, 0};
        for (int d = 0; d < D; ++d) p[d] = x[i][d];
        points->SetPoint(i, p);
    }
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetVerts(verts);

    vtkNew<vtkLongLongArray> id;
    id->SetName("id");
    id->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) id->SetValue(i, set.id()[i]);
    poly->GetPointData()->AddArray(id);
    for (const auto& name : scalars) {
        const auto& f = set.scalar(name);
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfValues(n);
        for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, f[i]);
        poly->GetPointData()->AddArray(a);
    }
    for (const auto& name : vectors) {
        const auto& f = set.vector(name);
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfComponents(3);
        a->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i) {
            double v[3] = {0, 0, 0};
            for (int d = 0; d < D; ++d) v[d] = f[i][d];
            a->SetTuple(i, v);
        }
        poly->GetPointData()->AddArray(a);
    }
    for (const auto& t : tensors) addTensor(*poly, set, t);

    std::string tmp = temporaryName(path);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    if (format == VtkFormat::appended) {
        // Raw bytes after the XML: smallest and fastest, but Debian 12's ParaView 5.11 cannot
        // parse it (nor its base64 variant); only on request.
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
    } else {
        writer->SetDataModeToBinary(); // inline base64 in each DataArray: every reader takes it
    }
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) runError("VTK could not write {}", tmp);
    commit(tmp, path);
}

template void writeVtp<2>(const std::string&, const ParticleSet<2>&,
                          const std::vector<std::string>&, const std::vector<std::string>&,
                          const std::vector<TensorOutput>&, VtkFormat);
template void writeVtp<3>(const std::string&, const ParticleSet<3>&,
                          const std::vector<std::string>&, const std::vector<std::string>&,
                          const std::vector<TensorOutput>&, VtkFormat);

PvdCollection::PvdCollection(std::string dir, std::string caseName)
    : dir_(std::move(dir)), caseName_(std::move(caseName)) {}

std::string PvdCollection::pvdPath() const {
    return (fs::path(dir_) / (caseName_ + ".pvd")).string();
}

void PvdCollection::add(double time,
                        const std::vector<std::pair<std::string, std::string>>& blocks) {
    int part = 0;
    for (const auto& b : blocks) entries_.push_back({time, part++, b.first, b.second});
    write();
}

void PvdCollection::saveState(CheckpointWriter& out) const {
    std::vector<double> times, parts;
    std::vector<std::string> names, files;
    for (const auto& e : entries_) {
        times.push_back(e.time);
        parts.push_back(e.part);
        names.push_back(e.name);
        files.push_back(e.file);
    }
    out.doubles("pvd.time", times);
    out.doubles("pvd.part", parts);
    out.strings("pvd.name", names);
    out.strings("pvd.file", files);
}

void PvdCollection::loadState(CheckpointReader& in) {
    const auto times = in.doubles("pvd.time"), parts = in.doubles("pvd.part");
    const auto names = in.strings("pvd.name"), files = in.strings("pvd.file");
    if (parts.size() != times.size() || names.size() != times.size() ||
        files.size() != times.size())
        inputError("{}: the checkpoint's list of VTK files is inconsistent", in.origin());
    entries_.clear();
    for (std::size_t k = 0; k < times.size(); ++k)
        entries_.push_back({times[k], static_cast<int>(parts[k]), names[k], files[k]});
}

void PvdCollection::write() const {
    std::string text = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "  <Collection>\n";
    for (const auto& e : entries_)
        text +=
            fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"{}\" name=\"{}\" file=\"{}\"/>\n",
                        e.time, e.part, e.name, e.file);
    text += "  </Collection>\n</VTKFile>\n";
    fs::create_directories(dir_); // at the first write: a refused case leaves no VTK/
    writeFileAtomically(pvdPath(), text);
}

} // namespace tfsph
