# Defaults of system/controlDict. A key listed here may be omitted from a case.
application: tfsphSolver   # the solver application that runs the case
libs: []                   # plugin libraries loaded at start-up (relative: case dir, case/lib, system path)
maxSteps: 0                # stop after this many time steps; 0 = no limit
progressInterval: 10       # [s] wall time between progress lines when output is not a terminal
# endTime       [s]  required: simulated time at which the run stops
# writeInterval [s]  required: simulated time between VTK writes
