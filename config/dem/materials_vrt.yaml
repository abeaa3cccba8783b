# VRT soil-bin materials (spec section 5). Units SI. No key has a default: all are required.
species:
  tool:   {density: 7860, shear_modulus: 7.9e10, poisson: 0.3}   # steel blades: rho1 (kg/m^3), G1 (Pa), nu1
  tilled: {density: 1280, shear_modulus: 6.0e7, poisson: 0.38}   # tilled soil 0-150 mm: rho2, G2, nu2
  pan:    {density: 1500, shear_modulus: 1.0e8, poisson: 0.3}    # plough pan: rho3, G3, nu3
  straw:  {density: 241,  shear_modulus: 1.0e6, poisson: 0.4}    # rice straw: rho4, G4, nu4
interactions:   # restitution e, static friction mu, rolling friction mu_r (constant directional torque);
                # optional surface_energy: JKR gamma (J/m^2, default 0 = plain Hertz)
  - {a: tilled, b: tilled, restitution: 0.6, friction: 0.5, rolling_friction: 0.6}   # soil-soil e1, mu, mu_r
  - {a: tilled, b: pan,    restitution: 0.6, friction: 0.5, rolling_friction: 0.6}   # CHOSEN: as soil-soil
  - {a: pan,    b: pan,    restitution: 0.6, friction: 0.5, rolling_friction: 0.6}   # CHOSEN: as soil-soil
  - {a: tilled, b: tool,   restitution: 0.6, friction: 0.6, rolling_friction: 0.35}  # soil-tool e2
  - {a: pan,    b: tool,   restitution: 0.6, friction: 0.6, rolling_friction: 0.35}  # CHOSEN: as soil-tool
  - {a: tilled, b: straw,  restitution: 0.5, friction: 0.5, rolling_friction: 0.05, surface_energy: 0.1}  # soil-straw e3  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: pan,    b: straw,  restitution: 0.5, friction: 0.5, rolling_friction: 0.05, surface_energy: 0.1}  # CHOSEN: as soil-straw  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: straw,  b: tool,   restitution: 0.3, friction: 0.3, rolling_friction: 0.01}  # straw-tool e4
  - {a: straw,  b: straw,  restitution: 0.23, friction: 0.45, rolling_friction: 0.25} # CHOSEN: PLANT's straw-straw (VRT gives none)
  - {a: tool,   b: tool,   restitution: 0.5, friction: 0.5, rolling_friction: 0.0}   # never in contact; required for completeness
# Hertz-Mindlin with bonding (the studies' EDEM soil model): once the bed has settled, every pair of these species
# whose surfaces are closer than `gap` (m) is joined by a parallel bond (parallel_bond.hpp):
# normal_stiffness, shear_stiffness k_n, k_s (N/m^3, per bond area), critical_normal and
# critical_shear sigma_c, tau_c (Pa), radius_ratio R_b / min(R_i, R_j), and optionally
# moment_contribution beta in [0, 1] (the moments' share in the bond's stresses, default 1). Remove the list for
# cohesionless soil. The study prints no bond parameters. Stiffness (CHOSEN): k_n A
# is the Hertz normal stiffness of two 5 mm tilled-soil spheres at a 0.1 mm overlap
# (2 E* sqrt(R* delta) = 9.7e4 N/m, A = pi (5 mm)^2), k_s = k_n / 2. The column's tension
# test gives a Young's modulus of 6.2-6.4 MPa: a soft clay's, 50-200 tsf = 4.8-19 MPa (US
# Army Corps of Engineers EM 1110-1-1904, Table D-3), as a loosened tilled layer should be.
# Strengths (2026-12-22, twelfth session), to two targets on `bench/soil_columns/vrt.yaml`:
# - a clay's tensile strength, c / 3: a saturated clay's unconfined compressive strength q_u
#   is about 6 times its tensile strength (Tamrakar et al. 2005, Soils and Foundations 45(6)
#   103-110) and c = q_u / 2 (CHOSEN for this 41 % clay, as for CULT's). The bonds before
#   (2.04e5 Pa in tension and shear, moment_contribution 1) gave c = 29.9 kPa and 46.6 kPa in
#   tension, 1.56 c. `agri dem calibrate strength ... --fit
#   cohesion_pa=2.99e4,tensile_strength_pa=9.97e3` at moment_contribution 0 (as CULT's:
#   with the moments in, the bonds break from bending before any shear strength counts) gave
#   x 0.162 normal and x 0.897 shear: c = 28.8 kPa, 9.7 kPa in tension (0.34 c);
# - the study's firmness 3.21e5 Pa over the 150 mm tilled layer, pushed at ASABE S313's
#   30 mm/s (`agri dem calibrate cone`). At those strengths the cone read 421 kPa: without the
#   moments the bonds outlast the cone's bending. Both strengths scaled together: 304 kPa at
#   x 0.73 and 338 kPa at x 0.77, so x 0.75 (the two interpolated): 335 kPa (+4.4 %, within
#   the fit's 5 %; the cone scatters by a few per cent between runs). At x 0.75 the column
#   gives c = 22.5 kPa, phi = 5.4 deg, 6.96 kPa in tension (0.31 c) at 0.12 % strain
#   (bench/soil_columns/README.md).
# The pan's bonds as the tilled layer's (CHOSEN: the study gives the pan no firmness of its own).
bonds:
  - {a: tilled, b: tilled, normal_stiffness: 1.2e9, shear_stiffness: 6.0e8, critical_normal: 2.480e4, critical_shear: 1.373e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: tilled, b: pan,    normal_stiffness: 1.2e9, shear_stiffness: 6.0e8, critical_normal: 2.480e4, critical_shear: 1.373e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: pan,    b: pan,    normal_stiffness: 1.2e9, shear_stiffness: 6.0e8, critical_normal: 2.480e4, critical_shear: 1.373e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
