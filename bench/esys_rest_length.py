# Where an ESyS-Particle BrittleBeamPrms bond rests (bench/README.md, "ESyS-Particle"): two spheres of
# radius 1 mm, 1e-5 kg, centres 2 mm + GAP apart, bonded by an explicit connection, undamped; prints
# their speeds after 10 steps of 2e-8 s. Zero at GAP 0 and not at GAP > 0: the bond's rest length is
# r_i + r_j, not the distance at which it was made.
#   mpirun -np 2 esysparticle bench/esys_rest_length.py GAP
import sys
from esys.lsm import LsmMpi, BrittleBeamPrms
from esys.lsm.util import Vec3, BoundingBox
from esys.lsm.geometry import SimpleSphere, TaggedIdConnection


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: esysparticle esys_rest_length.py GAP [m, in [0, 1e-3]]\n")
        sys.exit(2)
    gap = float(sys.argv[1])
    if not 0 <= gap <= 1e-3:
        sys.stderr.write("esys_rest_length.py: GAP %g m is outside [0, 1e-3]\n" % gap)
        sys.exit(2)
    sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])
    sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.6e-3, verletDist=1e-4)
    sim.setTimeStepSize(2e-8)
    sim.setSpatialDomain(BoundingBox(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01)))
    sim.createParticles([SimpleSphere(centre=Vec3(0, 0, 0), radius=1e-3, id=1, tag=1, mass=1e-5),
                         SimpleSphere(centre=Vec3(2e-3 + gap, 0, 0), radius=1e-3, id=2, tag=1, mass=1e-5)])
    sim.createConnections([TaggedIdConnection(1, 2, 1)])
    sim.createInteractionGroup(BrittleBeamPrms(name="bond", youngsModulus=78e9, poissonsRatio=0.25,
                                               cohesion=1e12, tanAngle=1.0, tag=1))
    sim.setNumTimeSteps(10)
    for _ in range(10):
        sim.runTimeStep()
    speeds = [p.getVelocity().norm() for p in sim.getParticleList()]
    print("ESYS rest length: gap %g m, speeds after 10 steps %s m/s" % (gap, " ".join("%.4g" % v for v in speeds)))
    sys.stdout.flush()
    sim.exit()


main()
