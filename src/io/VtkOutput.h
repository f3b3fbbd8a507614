#pragma once
// VTK XML output: one binary, zlib-compressed .vtp per particle set and write time, listed in
// VTK/<case>.pvd with one `part` per set so ParaView opens one time series whose blocks are
// named as the case names them. Every file is written to a temporary name and renamed.

#include "core/ParticleSet.h"

#include <string>
#include <vector>

namespace tfsph {

class CheckpointReader;
class CheckpointWriter;

/// Writes `set` (positions, every scalar and vector field listed, and "id") to `path`.
template <int D>
void writeVtp(const std::string& path, const ParticleSet<D>& set,
              const std::vector<std::string>& scalars, const std::vector<std::string>& vectors);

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
