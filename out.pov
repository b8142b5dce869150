camera { // following POV-Ray, x is right, y is up, and z is to the scene
   location <0, 0, 3>
   up <0, 0, 1>
   right <1.33333, 0, 0>
   look_at <0, 0, 0>
}

