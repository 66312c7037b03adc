LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26-19:42:32 by buildd, git commit unknown)
  orthogonal box = (0 0 0) to (0.0452548 0.0452548 0.0452548)
  1 by 1 by 1 MPI processor grid
  16384 atoms
Setting up run at Sun Dec 13 20:37:42 2026

flatjoint: installed 53323 bonds at step 0 (mean bond coordination 6.50916, 2 x 8 elements); no bond is installed later
flatjoint/weibull: types 1-1: 53323 bonds drawn (m 3, sigma0 6e+06, seed 4812, scatter tensile): mean 5.36989e+06 (law 5.35788e+06), CoV 0.362378 (law 0.363447), min 97512, max 1.30273e+07
flatjoint: critical time step 6.00262e-08 s (translational 6.78588e-08 s, rotational 6.00262e-08 s); time step 1e-09 s = 0.0166594 of it (limit 1)
Memory usage per processor = 64.788 Mbytes
    Step    Atoms         KinEng            CPU 
       0    16384              0              0 
Loop time of 6.51e-07 on 1 procs for 0 steps with 16384 atoms, finish time Sun Dec 13 20:37:42 2026


Pair  time (%) = 0 (0)
Neigh time (%) = 0 (0)
Comm  time (%) = 0 (0)
Outpt time (%) = 0 (0)
Other time (%) = 6.51e-07 (100)

Nlocal:    16384 ave 16384 max 16384 min
Histogram: 1 0 0 0 0 0 0 0 0 0
Nghost:    0 ave 0 max 0 min
Histogram: 1 0 0 0 0 0 0 0 0 0
Neighs:    92256 ave 92256 max 92256 min
Histogram: 1 0 0 0 0 0 0 0 0 0

Total # of neighbors = 92256
Ave neighs/atom = 5.63086
Neighbor list builds = 0
Dangerous builds = 0
