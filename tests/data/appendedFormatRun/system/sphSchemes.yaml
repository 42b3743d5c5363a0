# SPH discretisation, each model chosen by name.
kernel: cubicSpline         # cubicSpline | wendlandC2
integrator: symplecticEuler # symplecticEuler | leapfrog | verlet
wallModel: adami            # adami (Adami, Hu & Adams 2012 ghost-particle walls)
viscosity:
  model: artificial         # artificial (Monaghan) | laplacian (seed eq. 2.5 with nu)
  alpha: 0.02
