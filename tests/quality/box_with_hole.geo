// A block with a cylindrical through-hole and a spherical pocket (OpenCASCADE kernel),
// meshed by `gmsh -3` with its default quality (Delaunay, optimised): Steiner points inside.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
Cylinder(2) = {0.6, 0.5, -0.1, 0, 0, 1.2, 0.25};
Sphere(3) = {1.45, 0.5, 1.0, 0.3};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2, 3}; Delete; }
Mesh.CharacteristicLengthMax = 0.045;
