# Defaults of constant/phaseProperties.
# gravity  [m/s^2] required: body acceleration vector, D components
# phases   required: the phases by name (the names geometry blocks and the output use), each a
#          dictionary with its material and that material's keys below
# material required: weaklyCompressible | elastoPlastic, the material of a phase
materials:                     # the defaults of a phase by its material (not a key of a case)
  weaklyCompressible:          # water
    eos: {type: Tait}          # Tait | linear | plugin
    viscosity: {type: none}    # none | MorrisLaminar
    # rho0 [kg/m^3] required: reference density
    # c0   [m/s]    required: reference (numerical) speed of sound, >= 10 x the largest speed
  elastoPlastic:               # soil
    dilatancy: {type: none}    # none | PailhaPouliquen
    dampingCoefficient: 0      # [1/s] velocity damping xi (a -= xi v), for settling to a static state
    dampingEndTime: 0          # [s] damping acts while t < dampingEndTime; 0 = the whole run
    # rho0 [kg/m^3] required: bulk density of the skeleton (dry soil)
    # law  required: {type: linearElastic | DruckerPragerAssociated | DruckerPragerNonAssociated, ...}
    # phi0 [-] initial solid volume fraction: required with a dilatancy closure, optional otherwise
