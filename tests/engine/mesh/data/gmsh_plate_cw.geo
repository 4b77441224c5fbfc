// A 2 x 1 plate whose curve loop runs clockwise: Gmsh orients its quads clockwise too.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,4}; Line(2) = {4,3}; Line(3) = {3,2}; Line(4) = {2,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{2,4} = 3; Transfinite Curve{1,3} = 2; Transfinite Surface{1}; Recombine Surface{1};
Periodic Curve {3} = {1} Translate {2,0,0};
Physical Curve("left") = {1};
Physical Curve("right") = {3};
Physical Surface("plate") = {1};
