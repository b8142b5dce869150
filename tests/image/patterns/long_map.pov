// Pattern test: colour maps of 200 and 90 entries (POV-Ray allows 256), written by #for loops,
// on a flat-lit plane and sphere: every entry must reach the shader.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 right x*4/3 angle 60 }
plane { z, 1
  pigment { gradient x
    color_map {
      #for (I, 0, 199)
        [I/199 rgb <0.5 + 0.5*sin(I*0.11), 0.5 + 0.5*cos(I*0.07), mod(I, 40)/39>]
      #end
    }
    scale 4 translate -2*x }
  finish { ambient 1 diffuse 0 }
}
sphere { <0.6, 0.2, 0>, 1.1
  pigment { radial frequency 2
    color_map {
      #for (I, 0, 89)
        [I/89 rgb <mod(I, 30)/29, 0.3 + 0.6*(I > 60), 0.8*(I < 20)>]
      #end
    }
    rotate x*90 }
  finish { ambient 1 diffuse 0 }
}
