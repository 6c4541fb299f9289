// SPDX-License-Identifier: Apache-2.0
// Scene S1 of bench/README.md (the lecture's sphere grid) for POV-Ray 3.7, the peer in run-s1.sh.
// Phong highlights (phong ks, phong_size n), ambient 0.1 with ambient light 1, diffuse 0.45,
// one white point light (not `shadowless`: such lights make no highlights); +Q3 skips shadow
// rays; File_Gamma=1 writes linear values, as illum does for this scene.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 1 }
camera {
  perspective
  location <0, 0, 20>
  look_at <0, 0, 0>
  right -x * 16 / 9   // -x: a right-handed frame like illum's (POV-Ray is left-handed)
  up y
  angle 40
}
light_source { <-10, 10, 15> color rgb 1 }
background { color rgb 0 }
#declare Ns = array[5] {3, 5, 10, 27, 200};
#declare Kss = array[3] {0.1, 0.25, 0.5};
#for (Row, 0, 2)
  #for (Col, 0, 4)
    sphere {
      <-5 + 2.5 * Col, 2.5 - 2.5 * Row, 0>, 1
      pigment { color rgb 1 }
      finish { ambient 0.1 diffuse 0.45 phong Kss[Row] phong_size Ns[Col] }
    }
  #end
#end
