# SPH discretisation, each model chosen by name. The recommended free-surface setup of
# docs/validation.md (Wendland C2 at 4 dp, the density by continuity with Fourtakas diffusion),
# with two changes this violent flow needs (measured; README.md's tutorials table):
#  - artificial viscosity instead of the water's own (laplacian). At this scale the roll
#    accelerates the lower chamfers along their normal by 4 g at the start and 9 g at the end:
#    faster than gravity, so the water leaves the walls there (walls push, never pull) and
#    slams back, and as each cavity closes a jet runs along the wall. With laplacian viscosity
#    the jets reached 50-100 m/s, particles slid into the wall layers (29 by 4 s) and ran
#    inside them, and the run blew up at t = 6.6 s (rho/rho0 - 1 > 0.3 inside the floor);
#    c0 = 400 m/s did not stop it (10 particles in the walls by 4 s, at 1.6 times the steps).
#    alpha = 0.02 damps each slam's approach (docs/caseFormat.md: artificial viscosity is
#    for violent impacts);
#  - particle shifting, which keeps the particles evenly spaced where cavities open and close:
#    with both, none entered a wall in the first 5 s (with alpha alone, 4), and over the 40 s
#    at most 10 lie more than dp/2 and none more than 2 dp inside a wall at any write.
kernel: wendlandC2          # cubicSpline | wendlandC2 (with supportRadiusRatio 4)
integrator: symplecticEuler # symplecticEuler | leapfrog | verlet
wallModel: adami            # adami (Adami, Hu & Adams 2012 ghost-particle walls)
viscosity:
  model: artificial         # artificial (Monaghan, alpha) | laplacian (water's nu) | morris
  alpha: 0.02
density:
  model: continuity         # continuity | summation (the seed's eq. 2.3)
  diffusion: fourtakas      # fourtakas | molteni | none (delta-SPH density diffusion)
  delta: 0.1
shifting:
  model: fickian            # none | fickian (Lind et al. 2012)
