# Defaults of system/controlDict. A key listed here may be omitted from a case.
application: tfsphSolver   # the solver application that runs the case
libs: []                   # plugin libraries loaded at start-up (relative: case dir, case/lib, system path)
maxSteps: 0                # stop after this many time steps; 0 = no limit
progressInterval: 10       # [s] wall time between progress lines when output is not a terminal
# endTime       [s]  required: simulated time at which the run stops
# writeInterval [s]  required: simulated time between VTK writes
vtkFormat: binary          # binary (inline base64, read by every ParaView) | appended (raw, faster, smaller; not read by Debian 12's ParaView 5.11)
restart: none              # none | latest (the newest file in checkpoint/) | a checkpoint file
checkpoint:
  interval: 0              # [s] simulated time between checkpoints; 0 = none on sim time
  wallInterval: 0          # [s] wall-clock time between checkpoints; 0 = none on wall time
  keep: 2                  # newest checkpoints kept in checkpoint/ (older ones are deleted)
diagnosis:
  minDensityRatio: 0.1     # stop when a particle's density < minDensityRatio * rho0
  minTimeStepRatio: 1e-3   # stop when the stable time step < ratio * the initial estimate
  escapedParticles: stop   # stop | remove: particles that leave the domain
  lastGoodStateEvery: 10   # [steps] keep the state this often to write it on a blow-up; 0 = never
