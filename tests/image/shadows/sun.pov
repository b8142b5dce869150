// Shadow test: a sun 4·10^5 units from a terrain 6 units across (advanced/landscape.pov lights
// its own so). Float distances from the light are exact to 0.03 units only, the size of the
// terrain's relief: its maps measure from a point near the casters instead (ShadowTiles.h).
// The terrain shades itself where its slopes turn from the sun; a sphere (a ray-cast impostor
// in the maps too) and a box cast onto it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <3.0, 2.3, 0.9> direction y sky z up z right x*4/3 look_at <0, 0, 0.1> angle 38 }
light_source { <1.0, 4.0, 1.3>*100000 color rgb <1.5, 1.4, 1.1> }
height_field {
  function 160, 160 { pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
  rotate -90*x scale <6, 6, -0.4> translate <-3, -3, 0>
  pigment { rgb <0.9, 0.75, 0.5> }
}
sphere { <0.4, 0.6, 0.35>, 0.25 pigment { rgb <0.9, 0.3, 0.2> } }
box { <-0.6, -0.3, 0>, <-0.2, 0.1, 0.6> rotate z*20 pigment { rgb <0.3, 0.5, 0.9> } }
