# Defaults of system/sphSchemes.
kernel: {type: WendlandC2}             # smoothing kernel: WendlandC2 | CubicSpline | plugin
hdx: 1.5                               # h / dx, smoothing length over particle spacing [-]
cfl: 0.2                               # Courant number of the adaptive time step, in (0, 1]
timeIntegration: {type: Symplectic}    # Symplectic | Verlet
artificialViscosity: {type: Monaghan}  # of the water phase: Monaghan | none
densityDiffusion: {type: Fourtakas}    # of the water phase: Fourtakas | MolteniColagrossi | none
soil:                                  # schemes of the soil phase
  artificialViscosity: {type: none}    # Monaghan | none (alpha, beta with the soil sound speed)
  artificialStress: {type: none}       # MonaghanGray | none, against the tensile instability
  stressDiffusion: {type: none}        # MolteniColagrossi | none: delta-SPH diffusion of the stress
  timeStep: 0                          # [s] fixed time step; 0 = adaptive (a step above the stable one is reduced, with a warning)
