# SPH discretisation, each model chosen by name: the recommended setup of docs/validation.md
# (no particle pairing; a surface that keeps rho0; the water's own viscosity).
kernel: wendlandC2          # cubicSpline | wendlandC2 (with supportRadiusRatio 4)
integrator: symplecticEuler # symplecticEuler | leapfrog | verlet
wallModel: adami            # adami (Adami, Hu & Adams 2012 ghost-particle walls)
viscosity:
  model: laplacian          # laplacian (water's nu) | morris | artificial (Monaghan, alpha)
density:
  model: continuity         # continuity | summation (the seed's eq. 2.3)
  diffusion: fourtakas      # fourtakas | molteni | none (delta-SPH density diffusion)
  delta: 0.1
