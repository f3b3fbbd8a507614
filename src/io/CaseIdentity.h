#pragma once
// The identity a checkpoint records of the case that wrote it, so that a restart refuses a
// checkpoint of another case, build or dimension.

#include "core/Checkpoint.h"
#include "io/Case.h"

namespace tfsph {

/// The keys of system/controlDict that may change between a run and its restart: they steer
/// the run (when to stop, write, check) but not the state it computes.
const std::vector<std::string>& restartableControlKeys();

/// The identity of `c` as this build runs it: build, dimension and one hash per dictionary of
/// its content (comments and layout do not count) without the restartable keys.
CheckpointIdentity identityOf(const Case& c);

} // namespace tfsph
