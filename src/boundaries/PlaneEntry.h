#pragma once
// A plane of a boundary condition's dictionary, {point: [...], normal: [...]} of the scene's
// dimension, with a unit normal: an overflow's planes, a mirror, an inlet's exit.

#include "core/Dictionary.h"

#include <Eigen/Core>

#include <string>

namespace tfsph {

struct PlaneEntry {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< unit
};

/// Reads `point` and `normal` of `entry` (the trailing components zero in 2D); a zero normal
/// fails with "the normal of <what> must not be zero (<hint>)".
inline PlaneEntry readPlane(const Dictionary& entry, int dimension, const std::string& what,
                            const std::string& hint) {
    auto vec = [&](const char* key) {
        const Eigen::VectorXd v = dimension == 2 ? Eigen::VectorXd(entry.getVec<2>(key))
                                                 : Eigen::VectorXd(entry.getVec<3>(key));
        Eigen::Vector3d out = Eigen::Vector3d::Zero();
        out.head(dimension) = v;
        return out;
    };
    PlaneEntry p;
    const Eigen::Vector3d n = vec("normal");
    p.point = vec("point");
    if (!(n.norm() > 0))
        entry.fail("normal", "the normal of " + what + " must not be zero (" + hint + ")");
    p.normal = n.normalized();
    return p;
}

} // namespace tfsph
