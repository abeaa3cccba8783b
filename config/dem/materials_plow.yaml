# PLOW soil-bin materials (spec section 5). Units SI. All keys required.
species:
  tool:   {density: 7865, shear_modulus: 7.9e10, poisson: 0.3}   # steel
  tilled: {density: 2315, shear_modulus: 1.82e6, poisson: 0.37}  # soil (particle density)
  pan:    {density: 2315, shear_modulus: 1.82e6, poisson: 0.37}  # CHOSEN: the pan as the soil (the study gives one soil)
  straw:  {density: 241,  shear_modulus: 1.0e6, poisson: 0.4}    # straw
interactions:  # optional surface_energy: JKR gamma (J/m^2, default 0 = plain Hertz)
  - {a: tilled, b: tilled, restitution: 0.363, friction: 0.422, rolling_friction: 0.282}  # soil-soil
  - {a: tilled, b: pan,    restitution: 0.363, friction: 0.422, rolling_friction: 0.282}  # soil-soil
  - {a: pan,    b: pan,    restitution: 0.363, friction: 0.422, rolling_friction: 0.282}  # soil-soil
  - {a: tilled, b: tool,   restitution: 0.422, friction: 0.482, rolling_friction: 0.222}  # soil-steel
  - {a: pan,    b: tool,   restitution: 0.422, friction: 0.482, rolling_friction: 0.222}  # soil-steel
  - {a: tilled, b: straw,  restitution: 0.5, friction: 0.5, rolling_friction: 0.05, surface_energy: 0.1}       # soil-straw  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: pan,    b: straw,  restitution: 0.5, friction: 0.5, rolling_friction: 0.05, surface_energy: 0.1}       # soil-straw  (JKR gamma 0.1 J/m^2 CHOSEN: the study uses JKR soil-straw but prints no value)
  - {a: straw,  b: tool,   restitution: 0.3, friction: 0.3, rolling_friction: 0.01}       # straw-steel
  - {a: straw,  b: straw,  restitution: 0.23, friction: 0.45, rolling_friction: 0.25}     # CHOSEN: PLANT's straw-straw
  - {a: tool,   b: tool,   restitution: 0.5, friction: 0.5, rolling_friction: 0.0}       # never in contact
# Hertz-Mindlin with bonding (keys as in materials_vrt.yaml): the study bonds its heavy clay
# but prints no parameters. CHOSEN: the bonds of materials_cult.yaml (the same clay), fitted
# there to the CULT heavy clay's shear strength (166 kPa, the only strength the studies print
# for a heavy clay) and to a saturated clay's tensile strength of c / 3 (bench/soil_columns/
# README.md). Until 2026-12-21 (ninth session) they were CULT's bonds before the
# tensile fit: 5.12e5 Pa in tension and shear, moment_contribution 1.
# Not yet moved with CULT's (2026-12-21, eleventh session): materials_cult.yaml's bonds are now
# 16 times stiffer (k_n = 6.4e9 N/m^3, a stiff clay's 46 MPa modulus) and 1.522e5 Pa in
# tension. These are CULT's bonds before that (4e8 N/m^3, 1.28e5 Pa; 2.9 MPa), which the PLOW
# runs in bench/scenarios/ used. The stiff bonds cut the stable step to a quarter, so a PLOW
# run takes four times as long (about 2 h for plow_body_bin.yaml): PLOW moves to them with
# its next run.
bonds:
  - {a: tilled, b: tilled, normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 1.28e5, critical_shear: 5.125e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: tilled, b: pan,    normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 1.28e5, critical_shear: 5.125e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
  - {a: pan,    b: pan,    normal_stiffness: 4.0e8, shear_stiffness: 2.0e8, critical_normal: 1.28e5, critical_shear: 5.125e5, radius_ratio: 1.0, moment_contribution: 0.0, gap: 0.0005}
