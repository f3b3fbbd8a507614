#include "core/Checkpoint.h"

#include "core/Error.h"

#include <fcntl.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace tfsph {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'T', 'F', 'S', 'P', 'H', 'C', 'K', 'P'};
constexpr std::uint32_t kFormatVersion = 1;

} // namespace

std::uint64_t fnv1a(const char* data, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t k = 0; k < n; ++k) {
        h ^= static_cast<unsigned char>(data[k]);
        h *= 1099511628211ull;
    }
    return h;
}

namespace {

template <class T> void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void putString(std::string& out, const std::string& s) {
    put(out, static_cast<std::uint32_t>(s.size()));
    out += s;
}
void putBytes(std::string& out, const void* data, std::size_t n) {
    out.append(static_cast<const char*>(data), n);
}

/// Bounds-checked reading of the encoded bytes; running off the end means a damaged file.
struct Cursor {
    const std::string& data;
    std::size_t pos, end;
    const std::string& origin;
    void need(std::size_t n) const {
        if (pos > end || n > end - pos)
            inputError("{}: the checkpoint is damaged or truncated (a record ends beyond its "
                       "data); delete it and restart from an older one",
                       origin);
    }
    template <class T> T get() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, data.data() + pos, sizeof(T));
        pos += sizeof(T);
        return v;
    }
    /// `count` items of `each` bytes follow (checked without overflow).
    void needItems(std::size_t count, std::size_t each) const {
        need(0);
        if (count > (end - pos) / each) need(end - pos + 1);
    }
    std::string getString() {
        const auto n = get<std::uint32_t>();
        need(n);
        std::string s = data.substr(pos, n);
        pos += n;
        return s;
    }
    void getBytes(void* out, std::size_t n) {
        need(n);
        if (n > 0) std::memcpy(out, data.data() + pos, n);
        pos += n;
    }
};

/// The GNU build id of the object (libtfsph) that holds this function: any change of the code
/// or of the compiler flags gives another one, and with it possibly other rounding.
std::string gnuBuildId() {
    static const char anchor = 0;
    struct Search {
        ElfW(Addr) address;
        std::string id;
    } search{reinterpret_cast<ElfW(Addr)>(&anchor), {}};
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* data) -> int {
            auto* s = static_cast<Search*>(data);
            bool mine = false;
            for (int k = 0; k < info->dlpi_phnum; ++k) {
                const auto& ph = info->dlpi_phdr[k];
                const ElfW(Addr) lo = info->dlpi_addr + ph.p_vaddr;
                if (ph.p_type == PT_LOAD && s->address >= lo && s->address < lo + ph.p_memsz)
                    mine = true;
            }
            if (!mine) return 0;
            for (int k = 0; k < info->dlpi_phnum; ++k) {
                const auto& ph = info->dlpi_phdr[k];
                if (ph.p_type != PT_NOTE) continue;
                auto* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
                const char* end = p + ph.p_memsz;
                while (p + sizeof(ElfW(Nhdr)) <= end) {
                    const auto* n = reinterpret_cast<const ElfW(Nhdr)*>(p);
                    const char* name = p + sizeof(ElfW(Nhdr));
                    const char* desc = name + ((n->n_namesz + 3) & ~3u);
                    if (n->n_type == NT_GNU_BUILD_ID && n->n_namesz == 4 &&
                        std::memcmp(name, "GNU", 4) == 0) {
                        for (std::size_t b = 0; b < n->n_descsz; ++b)
                            s->id += fmt::format("{:02x}", static_cast<unsigned char>(desc[b]));
                        return 1;
                    }
                    p = desc + ((n->n_descsz + 3) & ~3u);
                }
            }
            return 1;
        },
        &search);
    // Without a build-id note (a linker without --build-id) the compile time stands in for it.
    return search.id.empty() ? std::string("compiled ") + __DATE__ + " " + __TIME__ : search.id;
}

void writeAll(int fd, const std::string& bytes, const std::string& tmp) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            runError("cannot write checkpoint {}: {}", tmp, std::strerror(errno));
        }
        done += static_cast<std::size_t>(n);
    }
}

} // namespace

std::string buildIdentity() {
    return fmt::format("tfsph {}, build {}", TFSPH_VERSION, gnuBuildId());
}

// ---------------------------------------------------------------------------------------------

std::size_t CheckpointWriter::begin(char type, const std::string& name) {
    records_ += type;
    putString(records_, name);
    put(records_, std::uint64_t{0}); // the payload's size, set by end()
    return records_.size();
}

void CheckpointWriter::end(std::size_t payloadStart) {
    const auto size = static_cast<std::uint64_t>(records_.size() - payloadStart);
    std::memcpy(records_.data() + payloadStart - sizeof(size), &size, sizeof(size));
}

void CheckpointWriter::scalar(const std::string& name, double v) {
    const auto start = begin('d', name);
    put(records_, v);
    end(start);
}

void CheckpointWriter::integer(const std::string& name, std::int64_t v) {
    const auto start = begin('i', name);
    put(records_, v);
    end(start);
}

void CheckpointWriter::doubles(const std::string& name, const std::vector<double>& v) {
    const auto start = begin('D', name);
    putBytes(records_, v.data(), v.size() * sizeof(double));
    end(start);
}

void CheckpointWriter::strings(const std::string& name, const std::vector<std::string>& v) {
    const auto start = begin('S', name);
    put(records_, static_cast<std::uint64_t>(v.size()));
    for (const auto& s : v) putString(records_, s);
    end(start);
}

// Written straight into records_ (no temporary buffer): a per-step snapshot then reuses the
// same memory every step instead of faulting in fresh pages.
template <int D> void CheckpointWriter::set(const ParticleSet<D>& s) {
    static_assert(sizeof(Vec<D>) == D * sizeof(double), "vector fields must be packed doubles");
    const std::size_t n = s.size();
    const auto start = begin('P', "set:" + s.name());
    put(records_, static_cast<std::uint64_t>(n));
    put(records_, static_cast<std::uint32_t>(D));
    putBytes(records_, s.id().data(), n * sizeof(Index));
    auto fields = [&](const auto& map, std::size_t bytesPer) {
        std::uint32_t kept = 0;
        for (const auto& kv : map) kept += s.checkpointed(kv.first);
        put(records_, kept);
        for (const auto& [name, f] : map)
            if (s.checkpointed(name)) {
                putString(records_, name);
                putBytes(records_, f.data(), n * bytesPer);
            }
    };
    fields(s.scalars(), sizeof(double));
    fields(s.vectors(), sizeof(Vec<D>));
    end(start);
}

void CheckpointWriter::writeFile(const std::string& path, const CheckpointIdentity& id) const {
    std::string bytes(kMagic, sizeof(kMagic));
    put(bytes, kFormatVersion);
    putString(bytes, id.build);
    put(bytes, static_cast<std::uint32_t>(id.dimension));
    put(bytes, static_cast<std::uint32_t>(id.dictionaries.size()));
    for (const auto& [file, hash] : id.dictionaries) {
        putString(bytes, file);
        putString(bytes, hash);
    }
    put(bytes, static_cast<std::uint64_t>(records_.size()));
    bytes += records_;
    put(bytes, fnv1a(records_.data(), records_.size()));

    const fs::path p(path);
    const std::string tmp =
        (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(getpid())))
            .string();
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) runError("cannot create checkpoint {}: {}", tmp, std::strerror(errno));
    writeAll(fd, bytes, tmp);
    // On disk before the rename: a crash of the machine cannot leave an empty file under the
    // final name either.
    if (::fsync(fd) != 0 || ::close(fd) != 0)
        runError("cannot write checkpoint {}: {}", tmp, std::strerror(errno));
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) runError("cannot rename {} to {}: {}", tmp, path, ec.message());
}

// ---------------------------------------------------------------------------------------------

CheckpointReader::CheckpointReader(std::string records, std::string origin)
    : data_(std::move(records)), origin_(std::move(origin)) {
    index();
}

void CheckpointReader::index() {
    Cursor c{data_, 0, data_.size(), origin_};
    while (c.pos < c.end) {
        const char type = c.get<char>();
        const std::string name = c.getString();
        const auto size = c.get<std::uint64_t>();
        c.need(size);
        if (records_.count(name))
            inputError("{}: record '{}' appears twice (two components of the solver use one "
                       "name)",
                       origin_, name);
        records_[name] = {type, c.pos, static_cast<std::size_t>(size)};
        c.pos += size;
    }
}

CheckpointReader CheckpointReader::fromFile(const std::string& path,
                                            const CheckpointIdentity& expected) {
    std::ifstream in(path, std::ios::binary);
    if (!in) inputError("{}: cannot open the checkpoint", path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    if (bytes.size() < sizeof(kMagic) || bytes.compare(0, sizeof(kMagic), kMagic, 8) != 0)
        inputError("{}: not a tfsph checkpoint (no TFSPHCKP header)", path);
    Cursor c{bytes, sizeof(kMagic), bytes.size(), path};
    const auto version = c.get<std::uint32_t>();
    if (version != kFormatVersion)
        inputError("{}: checkpoint format version {}; this build reads version {}", path, version,
                   kFormatVersion);
    const std::string build = c.getString();
    const auto dimension = static_cast<int>(c.get<std::uint32_t>());
    std::vector<std::string> problems;
    if (dimension != expected.dimension)
        problems.push_back(fmt::format("it was written by a {}D run; this case is {}D", dimension,
                                       expected.dimension));
    const auto nDicts = c.get<std::uint32_t>();
    std::map<std::string, std::string> stored;
    for (std::uint32_t k = 0; k < nDicts; ++k) {
        std::string file = c.getString();
        stored[file] = c.getString();
    }
    for (const auto& [file, hash] : expected.dictionaries)
        if (stored[file] != hash)
            problems.push_back(fmt::format(
                "{} differs from the one of the run that wrote it (only endTime, writeInterval, "
                "maxSteps, progressInterval, checkpoint, restart and diagnosis of "
                "system/controlDict may change on restart)",
                file));
    if (build != expected.build)
        problems.push_back(fmt::format("it was written by {}; this is {} (a resumed run is "
                                       "bitwise identical only with the build that started it)",
                                       build, expected.build));
    if (!problems.empty())
        inputError("{}: refusing to restart from this checkpoint:\n  {}\nRestart with the "
                   "case and build that wrote it, or start afresh with restart: none",
                   path, fmt::join(problems, "\n  "));
    const auto size = c.get<std::uint64_t>();
    c.need(size);
    std::string records = bytes.substr(c.pos, size);
    c.pos += size;
    if (c.get<std::uint64_t>() != fnv1a(records.data(), records.size()))
        inputError("{}: the checkpoint is damaged (checksum mismatch); delete it and restart "
                   "from an older one",
                   path);
    return CheckpointReader(std::move(records), path);
}

CheckpointReader::Record& CheckpointReader::take(char type, const std::string& name) {
    auto it = records_.find(name);
    if (it == records_.end() || it->second.type != type)
        inputError("{}: the checkpoint has no record '{}' (it was written by another solver)",
                   origin_, name);
    it->second.read = true;
    return it->second;
}

double CheckpointReader::scalar(const std::string& name) {
    const auto& r = take('d', name);
    return Cursor{data_, r.offset, r.offset + r.size, origin_}.get<double>();
}

std::int64_t CheckpointReader::integer(const std::string& name) {
    const auto& r = take('i', name);
    return Cursor{data_, r.offset, r.offset + r.size, origin_}.get<std::int64_t>();
}

std::vector<double> CheckpointReader::doubles(const std::string& name) {
    const auto& r = take('D', name);
    std::vector<double> v(r.size / sizeof(double));
    if (!v.empty()) std::memcpy(v.data(), data_.data() + r.offset, v.size() * sizeof(double));
    return v;
}

std::vector<std::string> CheckpointReader::strings(const std::string& name) {
    const auto& r = take('S', name);
    Cursor c{data_, r.offset, r.offset + r.size, origin_};
    const auto count = c.get<std::uint64_t>();
    c.needItems(count, sizeof(std::uint32_t)); // each string has at least its length
    std::vector<std::string> v(count);
    for (auto& s : v) s = c.getString();
    return v;
}

std::pair<const char*, std::size_t> CheckpointReader::arrayBytes(const std::string& name,
                                                                 std::size_t each) {
    const auto& r = take('A', name);
    Cursor c{data_, r.offset, r.offset + r.size, origin_};
    const auto stored = c.get<std::uint32_t>();
    const std::size_t bytes = r.offset + r.size - c.pos;
    if (stored != each || bytes % each != 0)
        inputError("{}: record '{}' holds elements of {} bytes; this build reads {} bytes", origin_,
                   name, stored, each);
    return {data_.data() + c.pos, bytes};
}

namespace {
template <class Map> std::set<std::string> namesOf(const Map& m) {
    std::set<std::string> out;
    for (const auto& kv : m) out.insert(kv.first);
    return out;
}
} // namespace

template <int D> void CheckpointReader::set(ParticleSet<D>& s) {
    const auto& r = take('P', "set:" + s.name());
    Cursor c{data_, r.offset, r.offset + r.size, origin_};
    const auto n = static_cast<std::size_t>(c.get<std::uint64_t>());
    if (c.get<std::uint32_t>() != D)
        inputError("{}: set '{}' was written by a run of another dimension", origin_, s.name());
    c.needItems(n, sizeof(Index));
    s.resize(n);
    c.getBytes(s.id().data(), n * sizeof(Index));
    auto fields = [&](auto& map, auto fieldOf, std::size_t bytesPer, const char* kind) {
        const auto count = c.get<std::uint32_t>();
        std::set<std::string> seen;
        for (std::uint32_t k = 0; k < count; ++k) {
            std::string name = c.getString();
            if (!map.count(name))
                inputError("{}: set '{}' stores the {} field '{}', which this solver does not "
                           "have (fields here: {}); the checkpoint was written by another solver "
                           "or model selection",
                           origin_, s.name(), kind, name, fmt::join(namesOf(map), ", "));
            c.getBytes(fieldOf(name).data(), n * bytesPer);
            seen.insert(name);
        }
        std::size_t kept = 0;
        for (const auto& kv : map) kept += s.checkpointed(kv.first);
        if (seen.size() != kept)
            inputError("{}: set '{}' lacks {} fields of this solver (stored: {}; here: {})",
                       origin_, s.name(), kind, fmt::join(seen, ", "),
                       fmt::join(namesOf(map), ", "));
    };
    fields(
        s.scalars(), [&](const std::string& f) -> auto& { return s.scalar(f); }, sizeof(double),
        "scalar");
    fields(
        s.vectors(), [&](const std::string& f) -> auto& { return s.vector(f); }, sizeof(Vec<D>),
        "vector");
}

void CheckpointReader::finish() const {
    std::vector<std::string> unread;
    for (const auto& [name, r] : records_)
        if (!r.read) unread.push_back(name);
    if (!unread.empty())
        inputError("{}: records {} were not read by this solver (the checkpoint holds state it "
                   "would lose; was it written by another solver?)",
                   origin_, fmt::join(unread, ", "));
}

template void CheckpointWriter::set<2>(const ParticleSet<2>&);
template void CheckpointWriter::set<3>(const ParticleSet<3>&);
template void CheckpointReader::set<2>(ParticleSet<2>&);
template void CheckpointReader::set<3>(ParticleSet<3>&);

// ---------------------------------------------------------------------------------------------

CheckpointDirectory::CheckpointDirectory(const std::string& caseDir)
    : dir_((fs::path(caseDir) / "checkpoint").string()) {}

std::string CheckpointDirectory::pathFor(long step) const {
    fs::create_directories(dir_);
    return (fs::path(dir_) / fmt::format("step_{:09d}.ckpt", step)).string();
}

std::vector<std::pair<long, std::string>> CheckpointDirectory::files() const {
    std::vector<std::pair<long, std::string>> out;
    if (!fs::is_directory(dir_)) return out;
    for (const auto& e : fs::directory_iterator(dir_)) {
        const std::string name = e.path().filename().string();
        const std::string prefix = "step_", suffix = ".ckpt";
        if (!e.is_regular_file() || name.size() <= prefix.size() + suffix.size() ||
            name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const std::string digits =
            name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        if (digits.find_first_not_of("0123456789") == std::string::npos)
            out.emplace_back(std::stol(digits), e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string CheckpointDirectory::latest() const {
    const auto all = files();
    if (all.empty())
        inputError("system/controlDict: restart: latest, but {} holds no checkpoint "
                   "(step_NNNNNNNNN.ckpt); set checkpoint.interval or checkpoint.wallInterval "
                   "to write them, or restart: none",
                   dir_);
    return all.back().second;
}

std::size_t CheckpointDirectory::clear() const {
    const auto all = files();
    for (const auto& f : all) fs::remove(f.second);
    return all.size();
}

void CheckpointDirectory::prune(long step, int keep) const {
    std::vector<std::string> older;
    for (const auto& [s, path] : files())
        if (s <= step) older.push_back(path);
    for (std::size_t k = 0; k + static_cast<std::size_t>(keep) < older.size(); ++k)
        fs::remove(older[k]);
    const std::string mine = ".tmp" + std::to_string(getpid());
    for (const auto& e : fs::directory_iterator(dir_)) {
        const std::string name = e.path().filename().string();
        const bool ours = name.size() >= mine.size() &&
                          name.compare(name.size() - mine.size(), mine.size(), mine) == 0;
        if (name.size() > 1 && name[0] == '.' && name.find(".ckpt.tmp") != std::string::npos &&
            !ours)
            fs::remove(e.path());
    }
}

} // namespace tfsph
