# PLANT soil-bin materials (spec section 5). Units SI. All keys required.
species:
  tool:   {density: 7850, shear_modulus: 7.9e10, poisson: 0.3}   # 65Mn steel
  tilled: {density: 1850, shear_modulus: 1.0e6, poisson: 0.38}   # soil
  pan:    {density: 1850, shear_modulus: 1.0e6, poisson: 0.38}   # CHOSEN: the pan as the soil
  straw:  {density: 241,  shear_modulus: 1.0e6, poisson: 0.4}    # straw
  seed:   {density: 1200, shear_modulus: 1.0e6, poisson: 0.25}   # soybean seed (CHOSEN: typical soybean DEM density and Poisson ratio; the modulus reduced as the soil's)
interactions:  # optional surface_energy: JKR gamma (J/m^2, default 0 = plain Hertz)
  - {a: tilled, b: tilled, restitution: 0.6, friction: 0.6, rolling_friction: 0.4}     # soil-soil
  - {a: tilled, b: pan,    restitution: 0.6, friction: 0.6, rolling_friction: 0.4}     # soil-soil
  - {a: pan,    b: pan,    restitution: 0.6, friction: 0.6, rolling_friction: 0.4}     # soil-soil
  - {a: tilled, b: tool,   restitution: 0.6, friction: 0.6, rolling_friction: 0.05}    # soil-steel
  - {a: pan,    b: tool,   restitution: 0.6, friction: 0.6, rolling_friction: 0.05}    # soil-steel
  - {a: tilled, b: straw,  restitution: 0.18, friction: 0.52, rolling_friction: 0.32, surface_energy: 0.1}  # soil-straw  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: pan,    b: straw,  restitution: 0.18, friction: 0.52, rolling_friction: 0.32, surface_energy: 0.1}  # soil-straw  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: straw,  b: tool,   restitution: 0.34, friction: 0.32, rolling_friction: 0.015} # straw-steel
  - {a: straw,  b: straw,  restitution: 0.23, friction: 0.45, rolling_friction: 0.25}  # straw-straw
  # Seeds (dem_soil_node's seeding phase); CHOSEN: the PLANT study prints no seed parameters,
  # these are typical soybean values of the DEM literature.
  - {a: seed,   b: tilled, restitution: 0.3, friction: 0.5, rolling_friction: 0.1}    # seed-soil
  - {a: seed,   b: pan,    restitution: 0.3, friction: 0.5, rolling_friction: 0.1}    # seed-soil
  - {a: seed,   b: straw,  restitution: 0.4, friction: 0.4, rolling_friction: 0.05}   # seed-straw
  - {a: seed,   b: tool,   restitution: 0.5, friction: 0.3, rolling_friction: 0.01}   # seed-steel
  - {a: seed,   b: seed,   restitution: 0.6, friction: 0.1, rolling_friction: 0.01}   # seed-seed
  - {a: tool,   b: tool,   restitution: 0.5, friction: 0.5, rolling_friction: 0.0}    # never in contact
# Hertz-Mindlin with bonding (keys as in materials_vrt.yaml). The PLANT study prints neither
# bonds nor a soil strength: CHOSEN. Stiffness: k_n = 4e8 N/m^3, k_s = k_n / 2, as the CULT
# clay's were until 2026-12-21 (a soil this soft needs bonds stiffer than its Hertz contacts;
# its tension test gives 1.8 MPa, where the CULT clay's bonds now give a stiff clay's 46 MPa:
# not yet fitted to a modulus here). Strengths (2026-12-22, thirteenth session), to two
# targets on `bench/soil_columns/plant.yaml`, as the VRT clay's (materials_vrt.yaml):
# - a clay's tensile strength, c / 3 (Tamrakar et al. 2005; CHOSEN, as for VRT and CULT). The
#   bonds before (2.38e5 Pa in tension and shear, moment_contribution 1) gave c = 49.3 kPa and
#   50.7 kPa in tension, 1.03 c. `agri dem calibrate strength ... --fit
#   cohesion_pa=4.93e4,tensile_strength_pa=1.644e4` at moment_contribution 0 gave x 0.25
#   normal and x 1 shear: c = 50.5 kPa, 17.1 kPa in tension (0.34 c);
# - the firmness 3.21e5 Pa over the 150 mm layer at ASABE S313's 30 mm/s (CHOSEN target: the
#   VRT clay's, the only firmness the studies print). At those strengths the cone read
#   428 kPa. Both strengths scaled together: 282, 304, 341 kPa at x 0.69, 0.71, 0.75, so
#   x 0.73 (between the two nearest): 308 kPa (-4.1 %, within the fit's 5 %). At x 0.73 the
#   column gives c = 39.3 kPa, phi = 16.2 deg, 12.6 kPa in tension (0.32 c) at 0.73 % strain
#   (bench/soil_columns/README.md).
bonds:
  - {a: tilled, b: tilled, normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 4.344e4, critical_shear: 1.737e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: tilled, b: pan,    normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 4.344e4, critical_shear: 1.737e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: pan,    b: pan,    normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 4.344e4, critical_shear: 1.737e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
