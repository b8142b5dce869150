#version 3.7;
#include "colors.inc"
#declare A = array[3] { 1, 2, 3 };
#macro Row(N) #local I = 0; #while (I < N) sphere { <I, A[mod(I, 3)], 0>, 0.4 } #local I = I + 1; #end #end
#switch (A[1]) #case (2) Row(3) #break #else Row(1) #end
#for (K, 0, 2) #if (K = 1) #debug "one\n" #elseif (K > 1) #warning "two" #else box { -K, K } #end #end
#ifdef (Red) sphere { 0, 1 pigment { color Red } } #end
