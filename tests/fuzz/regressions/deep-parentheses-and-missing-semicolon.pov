#version 3.7;
sphere { 0, ((((((((((((1)))))))))))) }
#declare A = 1 #declare B = 2;
