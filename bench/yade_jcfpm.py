# YADE's JCFpm (Jointed Cohesive Frictional Particle Model) on the spheres of a LIGGGHTS data
# file, bonded where the surface gap is below 6e-5 m (about the flat joints' pairs), intact,
# undamped: the cost of a bonded pair-step in YADE for bench/run_side_by_side.sh.
#   yade -n -x bench/yade_jcfpm.py lattice_17.data 500
import sys, time
from yade import *  # noqa: F401,F403 (YADE's namespace)
data, steps = sys.argv[1], int(sys.argv[2])
atoms, rows = False, []
for line in open(data):
    f = line.split()
    if line.startswith('Atoms'):
        atoms = True
        continue
    if atoms and len(f) >= 7:
        rows.append((float(f[2]) / 2, float(f[4]), float(f[5]), float(f[6])))
mat = O.materials.append(JCFpmMat(young=78e9, poisson=0.5, frictionAngle=radians(30), density=2500,
                                  tensileStrength=1e12, cohesion=1e12))
for r, x, y, z in rows:
    O.bodies.append(sphere((x, y, z), r, material=mat))
factor = 1 + 6e-5 / (2 * min(r for r, _, _, _ in rows))
O.engines = [ForceResetter(),
             InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor, label='aabb')]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=factor, label='geom')],
                             [Ip2_JCFpmMat_JCFpmMat_JCFpmPhys(cohesiveTresholdIteration=1)],
                             [Law2_ScGeom_JCFpmPhys_JointedCohesiveFrictionalPM()]),
             NewtonIntegrator(damping=0)]
O.dt = 2e-8
O.step()
aabb.aabbEnlargeFactor = geom.interactionDetectionFactor = 1.0
bonds = sum(1 for i in O.interactions if i.isReal and i.phys.isCohesive)
t0 = time.time()
O.run(steps, True)
dt = time.time() - t0
print('YADE JCFpm: %d spheres, %d bonds, %d steps, %.3f us/part-step' % (len(rows), bonds, steps, dt / steps / len(rows) * 1e6))
