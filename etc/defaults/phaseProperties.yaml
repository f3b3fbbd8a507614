# Defaults of constant/phaseProperties.
# gravity  [m/s^2] required: body acceleration vector, D components
# phases   required: the phases by name (the names geometry blocks and the output use), each a
#          dictionary with its material and that material's keys (etc/defaults/models.yaml, material)
# material required: the material of a phase: weaklyCompressible | elastoPlastic | plugin
