// Reflection test: a no_image object (objectmods/no_image.pov) that the camera's rays miss but
// the mirror's reflected rays and the shadow rays meet. It is a pyramid of planes, scaled:
// POV-Ray bounds an intersection of planes by an infinite box, which the scale shrinks to
// 4·10^9 units, still to be read as infinite, not fitted by the shadow maps.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 3, -7> look_at <0, 1, 0> right x*4/3 angle 55 }
light_source { <-5, 9, -8> color rgb 1 }
plane { y, 0 pigment { rgb <0.35, 0.5, 0.65> } }
plane { z, 2.5 pigment { rgb <0.3, 0.3, 0.35> } finish { reflection 0.7 } }
#declare Pyramid = intersection {
  #for (I, 0, 5)
    plane { x, 0 rotate z*degrees(atan2(2.5/4, 1)) translate x*2.5 rotate y*60*I }
  #end
  plane { y, 0 inverse }
}
object { Pyramid scale 0.4 translate <-1.2, 0, 0.5> pigment { rgb <1, 1, 0.5> } no_image }
box { <0.8, 0, -0.5>, <2, 1.2, 0.7> rotate y*20 pigment { rgb <1, 0.5, 0.5> } }
