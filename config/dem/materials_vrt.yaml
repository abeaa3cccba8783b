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
