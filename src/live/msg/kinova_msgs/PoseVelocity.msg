# Cartesian velocity command of kinova-ros (m/s, rad/s, base frame); 100 Hz stream.
float32 twist_linear_x
float32 twist_linear_y
float32 twist_linear_z
float32 twist_angular_x
float32 twist_angular_y
float32 twist_angular_z
