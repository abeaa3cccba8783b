# Blade and rotor states of one implement at one instant.
Header header                # stamp of the kinematic state; frame_id = odom frame
string implement_frame
RotorState[] rotors
BladeState[] blades
