#pragma once
// Checkpoints: the complete state of a run in one binary file, so that a resumed run continues
// bit for bit. A solver lists its particle sets (ids and every scalar and vector field, by
// name; the count may differ from the case's initial one) and its named scalars; RunControl
// adds the time loop's own. The file is
//   magic "TFSPHCKP", format version, tfsph version, build id, dimension,
//   one hash per case dictionary, the records, a checksum of the records
// and is written to a temporary name, flushed to disk and renamed, so a killed run never leaves
// a half-written checkpoint under a name a restart would read.

#include "core/ParticleSet.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tfsph {

/// What a checkpoint must match to be resumed.
struct CheckpointIdentity {
    std::string build; ///< tfsph version and the library's GNU build id
    int dimension = 0;
    /// Per dictionary file: a hash of its content without the keys a restart may change
    /// (system/controlDict: endTime, writeInterval, maxSteps, progressInterval, checkpoint,
    /// restart, diagnosis).
    std::vector<std::pair<std::string, std::string>> dictionaries;
};

/// "tfsph <version>, build <GNU build id of libtfsph>".
std::string buildIdentity();

/// 64-bit FNV-1a hash (dictionary identities, state checksums).
std::uint64_t fnv1a(const char* data, std::size_t n);

/// Collects named records in memory; writeFile puts them in a checkpoint file.
class CheckpointWriter {
public:
    void scalar(const std::string& name, double v);
    void integer(const std::string& name, std::int64_t v);
    void doubles(const std::string& name, const std::vector<double>& v);
    void strings(const std::string& name, const std::vector<std::string>& v);
    /// A solver's own array of plain values (a neighbour list, positions at its build), with
    /// the element size, so that a reader of another element type refuses it.
    template <class T> void array(const std::string& name, const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>, "array records hold plain values");
        const auto start = begin('A', name);
        const auto each = static_cast<std::uint32_t>(sizeof(T));
        records_.append(reinterpret_cast<const char*>(&each), sizeof(each));
        records_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
        end(start);
    }
    /// Every field (scalar and vector, by name) and the ids of `set`, as record "set:<name>".
    template <int D> void set(const ParticleSet<D>& s);

    /// Starts again, keeping the memory (per-step snapshots reuse it).
    void clear() { records_.clear(); }
    const std::string& records() const { return records_; }
    /// Writes header, records and checksum to `path` atomically (temporary name, fsync, rename).
    void writeFile(const std::string& path, const CheckpointIdentity& id) const;

private:
    /// Starts a record; returns where its payload starts, for end() to record its size.
    std::size_t begin(char type, const std::string& name);
    void end(std::size_t payloadStart);
    std::string records_;
};

/// Reads the records of a checkpoint file (or of a CheckpointWriter's memory) by name.
class CheckpointReader {
public:
    /// Reads `path`; a file that is not a complete tfsph checkpoint, or one written by another
    /// build, dimension or case than `expected`, is an InputError saying which and what to do.
    static CheckpointReader fromFile(const std::string& path, const CheckpointIdentity& expected);
    /// Records made by CheckpointWriter::records(); `origin` names them in messages.
    CheckpointReader(std::string records, std::string origin);

    double scalar(const std::string& name);
    std::int64_t integer(const std::string& name);
    std::vector<double> doubles(const std::string& name);
    std::vector<std::string> strings(const std::string& name);
    template <class T> std::vector<T> array(const std::string& name) {
        static_assert(std::is_trivially_copyable_v<T>, "array records hold plain values");
        const auto bytes = arrayBytes(name, sizeof(T));
        std::vector<T> v(bytes.second / sizeof(T));
        if (!v.empty()) std::memcpy(v.data(), bytes.first, bytes.second);
        return v;
    }
    /// Replaces the particles of `s` with record "set:<name>": count, ids and every field. The
    /// stored fields must be exactly those of `s` (same solver and models).
    template <int D> void set(ParticleSet<D>& s);
    /// Every record must have been read: one left over is state this solver would lose.
    void finish() const;
    const std::string& origin() const { return origin_; }

private:
    struct Record {
        char type;
        std::size_t offset, size;
        bool read = false;
    };
    Record& take(char type, const std::string& name);
    /// The payload of array record `name` after checking its element size.
    std::pair<const char*, std::size_t> arrayBytes(const std::string& name, std::size_t each);
    void index();
    std::string data_, origin_;
    std::map<std::string, Record> records_;
};

/// The checkpoint files of a case directory: `<case>/checkpoint/step_<NNNNNNNNN>.ckpt`.
class CheckpointDirectory {
public:
    explicit CheckpointDirectory(const std::string& caseDir);
    std::string pathFor(long step) const;
    /// The file of the highest step; an InputError when there is none.
    std::string latest() const;
    /// Deletes all but the `keep` newest files older than or at `step`, and stale temporary
    /// files of killed runs.
    void prune(long step, int keep) const;
    /// Deletes every checkpoint (a fresh run starts a new series); returns how many.
    std::size_t clear() const;
    const std::string& dir() const { return dir_; }

private:
    std::vector<std::pair<long, std::string>> files() const;
    std::string dir_;
};

} // namespace tfsph
