// finish irid (pov-model.md §1.9): a thin film tints each light's diffuse and highlights, and a
// reflection (the floor's), by its interference at irid_wavelength (POV-Ray 3.7's default
// <0.70, 0.52, 0.48>); the film's thickness varies with turbulence (noise at the world point).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 2.2, -7> look_at <0, 0.8, 0> right x*4/3 angle 48 }
light_source { <-3, 6, -6> rgb 1 }
light_source { <5, 3, -4> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 }
  finish { reflection 0.35 irid { 0.5 thickness 0.4 } } }
sphere { <-2, 1, 0>, 0.9 pigment { rgb 1 }
  finish { diffuse 0.4 phong 0.6 irid { 0.6 thickness 0.8 } } }
sphere { <0, 1, 0.4>, 0.9 pigment { rgb <0.9, 0.8, 0.7> }
  finish { diffuse 0.3 specular 0.5 irid { 0.5 thickness 0.6 turbulence 0.7 } } }
sphere { <2, 1, 0>, 0.9 pigment { rgb 0.3 }
  finish { diffuse 0.5 irid { 0.4 thickness 1.2 turbulence 0.3 } } }
