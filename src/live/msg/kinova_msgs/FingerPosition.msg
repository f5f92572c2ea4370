# Finger positions of kinova-ros (0 open .. about 6800 closed).
float32 finger1
float32 finger2
float32 finger3
