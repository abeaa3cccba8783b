# The PLOW study's soil column for `bench/soil_calibration`: materials_plow.yaml, the
# study's 150 mm tilled layer over a 50 mm pan (the study's is 150 mm) at the porosities this
# clay pours to (tilled 0.41, pan 0.40, CHOSEN: the study prints none). At the PLOW scenario's
# step (0.2 of the Rayleigh time) this 150 mm layer pours to 0.396-0.41 at most; 0.42, what
# the reduced bin and the CULT column (40 us) pour to, is refused here.
# The bin is 0.3 x 0.3 m: only the density test pours it (the cone, shear box and cylinder
# make samples of their own).
materials: ../../config/dem/materials_plow.yaml
seed: 1
bed: {length: 0.3, width: 0.3, tilled_depth: 0.15, pan_depth: 0.05, tilled_porosity: 0.41, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.25, compact_max_time: 0.4}
timestep: {rayleigh_fraction: 0.2}
