#pragma once
// Reading tfsph's own VTK output back (post-processing apps and tests), with VTK's readers.

#include <map>
#include <string>
#include <vector>

namespace tfsph {

struct VtpData {
    std::vector<std::array<double, 3>> points;
    /// Every point array by name: components per point and the flat values.
    std::map<std::string, std::pair<int, std::vector<double>>> arrays;
};

/// Reads a .vtp file; a missing or unreadable file is a RunError naming it.
VtpData readVtp(const std::string& path);

struct PvdEntry {
    double time;
    std::string name; ///< block name (the phase or wall set)
    std::string file; ///< path relative to the .pvd's directory
};

/// Reads the DataSet entries of a .pvd collection.
std::vector<PvdEntry> readPvd(const std::string& path);

} // namespace tfsph
