# Defaults of constant/phaseProperties.
# gravity  [m/s^2] required: body acceleration vector, D components
water:
  eos: {type: Tait}          # Tait | linear | plugin
  viscosity: {type: none}    # none | MorrisLaminar
  # rho0 [kg/m^3] required: reference density
  # c0   [m/s]    required: reference (numerical) speed of sound, >= 10 x the largest speed
soil:
  dilatancy: {type: none}    # none | PailhaPouliquen
  dampingCoefficient: 0      # [1/s] velocity damping xi (a -= xi v), for settling to a static state
  dampingEndTime: 0          # [s] damping acts while t < dampingEndTime; 0 = the whole run
  # rho0 [kg/m^3] required: bulk density of the skeleton (dry soil)
  # law  required: {type: linearElastic | DruckerPragerAssociated | DruckerPragerNonAssociated, ...}
  # phi0 [-] initial solid volume fraction: required with a dilatancy closure, optional otherwise
