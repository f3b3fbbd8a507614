#pragma once
// VTK XML output: one zlib-compressed .vtp per particle set and write time, listed in
// VTK/<case>.pvd with one `part` per set so ParaView opens one time series whose blocks are
// named as the case names them. Every file is written to a temporary name and renamed.
// The data mode is controlDict's `vtkFormat`: `binary` (default) writes each array inline,
// base64-encoded, which every ParaView reads; `appended` writes raw bytes after the XML, a
// little smaller and faster, which Debian 12's ParaView 5.11 (its VTK 9.2 with the system
// expat 2.5.0) refuses ("not well-formed (invalid token)"): docs/caseReference.md.

#include "core/ParticleSet.h"
#include "io/VtkFormat.h"

#include <array>
#include <string>
#include <vector>

namespace tfsph {

class CheckpointReader;
class CheckpointWriter;

/// A tensor point array assembled from scalar fields: the nine components row by row, each a
/// field name or "" for a zero component.
struct TensorOutput {
    std::string name;
    std::array<std::string, 9> components;
};

/// Writes `set` (positions, every scalar, vector and tensor field listed, and "id") to `path`.
template <int D>
void writeVtp(const std::string& path, const ParticleSet<D>& set,
              const std::vector<std::string>& scalars, const std::vector<std::string>& vectors,
              const std::vector<TensorOutput>& tensors, VtkFormat format);

/// Writes `text` to `path` atomically (temporary file in the same directory, then rename).
void writeFileAtomically(const std::string& path, const std::string& text);

class PvdCollection {
public:
    /// `dir` is the case's VTK directory, `caseName` the .pvd's base name.
    PvdCollection(std::string dir, std::string caseName);
    /// Records one write time: the file of each set, relative to `dir`.
    void add(double time, const std::vector<std::pair<std::string, std::string>>& blocks);
    const std::string& dir() const { return dir_; }
    std::string pvdPath() const;
    /// The entries so far, for a checkpoint: a resumed run lists the same files.
    void saveState(CheckpointWriter& out) const;
    void loadState(CheckpointReader& in);

private:
    struct Entry {
        double time;
        int part;
        std::string name, file;
    };
    void write() const;
    std::string dir_, caseName_;
    std::vector<Entry> entries_;
};

} // namespace tfsph
