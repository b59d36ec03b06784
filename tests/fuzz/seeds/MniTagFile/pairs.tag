MNI Tag Point File
Volumes = 2;
% seed

Points =
 -20.659657 9.478082 31.333002 -29.034549 6.832183 27.751791 ""
 1 2 3 4 5 6 1 0 0 "label";
