ÿ&1
ta&front_half_angle_deg:o:es: *1
ssÿl