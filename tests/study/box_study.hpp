// The study tests' vessel: a 6 x 2 x 1 m box (300 panels) with its mass as two items, fore and aft.
#pragma once

namespace seaload::test {

inline const char* box_vessel = R"(seaload_study = 1
name = "box"
[vessel]
[vessel.generator]
shape = "box"
length = 6.0
beam = 2.0
draft = 1.0
panels = 300
[[vessel.mass.items]]
name = "aft"
mass = 6150.0
position = [-1.5, 0.0, -0.3]
radii_of_gyration = [0.6, 1.0, 1.0]
[[vessel.mass.items]]
name = "fore"
mass = 6150.0
position = [1.5, 0.0, -0.3]
radii_of_gyration = [0.6, 1.0, 1.0]
)";

}  // namespace seaload::test
