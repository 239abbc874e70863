// Two blocks sharing a face, as two physical volumes (regions): the interface stays.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
BooleanFragments{ Volume{1, 2}; Delete; }{}
Physical Volume("left") = {1};
Physical Volume("right") = {2};
Mesh.CharacteristicLengthMax = 0.07;
