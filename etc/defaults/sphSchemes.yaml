# Defaults of system/sphSchemes.
kernel: {type: WendlandC2}             # smoothing kernel: WendlandC2 | CubicSpline | plugin
hdx: 1.5                               # h / dx, smoothing length over particle spacing [-]
cfl: 0.2                               # Courant number of the adaptive time step, in (0, 1]
timeIntegration: {type: Symplectic}    # Symplectic | Verlet
# phases: the schemes of each phase by its name in constant/phaseProperties; a phase without an
#         entry takes every default of its material below
materials:                             # the defaults of a phase's schemes by its material (not a key of a case)
  weaklyCompressible:
    artificialViscosity: {type: Monaghan}  # Monaghan | none
    densityDiffusion: {type: Fourtakas}    # Fourtakas | MolteniColagrossi | none
    shifting: {type: none}                 # none | Xu | Lind: particle shifting after each step
  elastoPlastic:
    artificialViscosity: {type: none}    # Monaghan | none (alpha, beta with the soil sound speed)
    artificialStress: {type: none}       # MonaghanGray | none, against the tensile instability
    stressDiffusion: {type: none}        # MolteniColagrossi | none: delta-SPH diffusion of the stress
    timeStep: 0                          # [s] fixed time step; 0 = adaptive (a step above the stable one is reduced, with a warning)
    kernelGradientCorrection: false      # true: grad v times the inverse kernel moment (exact for linear fields: a sheared lattice is no volume change), the density rate from it
# interactions: the schemes of each interaction by its name in constant/phaseProperties; an
#         interaction without an entry takes every default of its type below
interactionTypes:                      # the defaults of an interaction's schemes by its type (not a key of a case)
  twoFluidMixture:
    volumeFractionReinitialisation: 40 # [steps] phi_l by Eq. 23 every N steps (Eq. 24 between); 0 = never
    dragNumber: 1.0                    # [-] dt <= dragNumber / drag relaxation rate, in (0, 10); explicit drag is stable below 2
    dragSlip: interpolated             # interpolated | pairwise: the drag (Eq. 4) on half the two particles' slips against the other phase interpolated at each (no spurious mixture viscosity), or on each pair's v_a - v_i as the paper's code (a viscosity C_d sigma^2 of the mixture, sigma^2 = 5/18 h^2)
    volumeFraction: normalised         # normalised | sum: Eq. 23 over the soil's kernel sum inside the mixture (no lattice error), or the paper's sum
