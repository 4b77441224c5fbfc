Point(1) = {0,0,0};
l[] = Extrude {2,0,0} { Point{1}; Layers{2}; };
s[] = Extrude {0,1,0} { Line{l[1]}; Layers{1}; Recombine; };
v[] = Extrude {0,0,1} { Surface{s[1]}; Layers{1}; Recombine; };
Physical Surface("bottom") = {s[1]};
Physical Volume("bar") = {v[1]};
