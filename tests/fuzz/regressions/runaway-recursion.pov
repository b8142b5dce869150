#macro M(A) M(A) #end M(1)
