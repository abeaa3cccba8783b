# operating_point_advisor_node parameters (private namespace ~). Model factors are in the
# models' real units: here X1 forward speed (m/s), X2 rotor speed (r/min), X3 straw length (cm).
# models: list, required, no default. One entry per response:
#   file: path of a model written by `agri doe fit --export` (the launch file fills it in)
#   goal: maximize | minimize | target | range
#   low / high: goal limits in response units, default the observed response range of the model
#   target: target goals only; weight: shape exponent, default 1; importance: default 1
speed_factor: X1            # model factor that is the forward speed (m/s), default X1
rotor_factor: X2            # model factor that is the rotor speed (r/min), default X2
rotor_joint: rotor_1_joint  # joint in implement/joint_states whose velocity is the rotor speed, default rotor_1_joint
rate: 1.0                   # Hz, default 1: recommendation rate
seed: 1                     # RNG seed of the multi-start optimiser, default 1
starts: 20                  # random starts, default 20
conditions: {X3: 10.0}      # initial condition values (model units), default {}; topics advisor/condition/<factor> update them
