#while (1)
