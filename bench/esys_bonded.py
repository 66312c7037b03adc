# ESyS-Particle's rotational elastic-brittle bonds (BrittleBeamPrms) on the spheres of a LIGGGHTS
# data file, for bench/run_side_by_side.sh: the same spheres (positions, radii, density), a bond on
# every pair whose surface gap is at most GAP (the flat joints' installation rule), intact
# (strengths out of reach), undamped, the grips (1.5 mm from the ends along z) held, unbonded
# contacts through FrictionPrms (excluded on bonded pairs), the same time step as bench/bench.in.
#   mpirun -np 2 esysparticle bench/esys_bonded.py DATA STEPS [GAP=6e-5]   (1 master + 1 worker)
#   ESYS_WORKERS=N: N workers (mpirun -np N+1)
# Prints "ESYS BrittleBeam: ..." with the wall time of the STEPS timed steps (after 2 set-up steps).
import os
import sys
import time
from esys.lsm import LsmMpi, BrittleBeamPrms, FrictionPrms
from esys.lsm.util import Vec3, BoundingBox
from esys.lsm.geometry import SimpleSphere, TaggedIdConnection


def read_atoms(path):
    """(id, radius, density, x, y, z) of the Atoms section of a LIGGGHTS granular data file."""
    rows, inside = [], False
    with open(path) as f:
        for line in f:
            words = line.split()
            if line.startswith('Atoms'):
                inside = True
            elif inside and len(words) >= 7:
                rows.append((int(words[0]), float(words[2]) / 2, float(words[3]),
                             float(words[4]), float(words[5]), float(words[6])))
            elif inside and words and not words[0].lstrip('-').isdigit():
                break
    return rows


def gap_pairs(rows, gap):
    """Pairs (id_a, id_b), id_a < id_b, whose surface gap is at most gap (a cell grid)."""
    cell = 2 * max(r[1] for r in rows) + gap
    grid = {}
    for k, (_, _, _, x, y, z) in enumerate(rows):
        grid.setdefault((int(x // cell), int(y // cell), int(z // cell)), []).append(k)
    pairs = []
    for (cx, cy, cz), members in grid.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for b in grid.get((cx + dx, cy + dy, cz + dz), ()):
                        for a in members:
                            if a < b and touching(rows[a], rows[b], gap):
                                pairs.append((rows[a][0], rows[b][0]))
    return pairs


def touching(p, q, gap):
    """Surface gap of spheres p, q at most gap."""
    d2 = (p[3] - q[3]) ** 2 + (p[4] - q[4]) ** 2 + (p[5] - q[5]) ** 2
    reach = p[1] + q[1] + gap
    return d2 <= reach * reach


def build(rows, pairs, workers, dt):
    """The ESyS simulation: spheres, bonds, unbonded friction, grips held."""
    sim = LsmMpi(numWorkerProcesses=workers, mpiDimList=[workers, 1, 1])
    rmax = max(r[1] for r in rows)
    sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5 * rmax + 1e-4, verletDist=1e-4)
    sim.setTimeStepSize(dt)
    lo = [min(r[3 + k] - r[1] for r in rows) - 5 * rmax for k in range(3)]
    hi = [max(r[3 + k] + r[1] for r in rows) + 5 * rmax for k in range(3)]
    sim.setSpatialDomain(BoundingBox(Vec3(*lo), Vec3(*hi)))
    zlo, zhi = min(r[5] for r in rows) + 0.0015, max(r[5] for r in rows) - 0.0015
    sim.createParticles([SimpleSphere(centre=Vec3(x, y, z), radius=r, id=pid, tag=1 + (z < zlo or z > zhi),
                                      mass=rho * 4.0 / 3.0 * 3.141592653589793 * r ** 3)
                         for pid, r, rho, x, y, z in rows])
    sim.createConnections([TaggedIdConnection(a, b, 1) for a, b in pairs])
    sim.createInteractionGroup(BrittleBeamPrms(name="bonds", youngsModulus=78e9, poissonsRatio=0.25,
                                               cohesion=1e12, tanAngle=1.0, tag=1))
    sim.createInteractionGroup(FrictionPrms(name="friction", youngsModulus=78e9, poissonsRatio=0.25,
                                            dynamicMu=0.5, staticMu=0.5))
    sim.createExclusion(interactionName1="bonds", interactionName2="friction")
    sim.setParticleNonDynamic(2)  # the grips (tag 2): forces computed, not integrated
    return sim


def largest_displacement(sim):
    """Largest distance of a sphere from its initial position [m]."""
    return max((p.getPosn() - p.getInitialPosn()).norm() for p in sim.getParticleList())


def workers_of_master():
    """/proc entries of the other processes mpirun started beside this master."""
    me, parent = os.getpid(), os.getppid()
    found = []
    for entry in os.listdir('/proc'):
        if not entry.isdigit() or int(entry) == me:
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                fields = f.read().rsplit(')', 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == parent:
            found.append((entry, fields))
    return found


def peak_kb(entry):
    """Peak resident set (VmHWM) of /proc/ENTRY [kB], 0 when it is gone."""
    try:
        with open('/proc/%s/status' % entry) as f:
            return max([0] + [int(l.split()[1]) for l in f if l.startswith('VmHWM')])
    except OSError:
        return 0


def worker_peak_kb():
    """Largest peak resident set of the workers [kB]."""
    return max([0] + [peak_kb(entry) for entry, _ in workers_of_master()])


def worker_cpu():
    """CPU seconds (user + sys) of the workers."""
    tick = os.sysconf('SC_CLK_TCK')
    return sum((int(f[11]) + int(f[12])) / tick for _, f in workers_of_master())


def refuse(message):
    """Exit 2 with MESSAGE, before any work."""
    sys.stderr.write("esys_bonded.py: %s\n" % message)
    sys.exit(2)


def parse_args(args):
    """DATA STEPS [GAP], checked: a readable file, STEPS in [1, 1e8], GAP in [0, 1e-3] m."""
    if len(args) not in (2, 3):
        refuse("usage: esysparticle esys_bonded.py DATA STEPS [GAP=6e-5]")
    if not os.access(args[0], os.R_OK):
        refuse("DATA %s is not a readable file" % args[0])
    try:
        steps = int(args[1])
        gap = float(args[2]) if len(args) == 3 else 6e-5
    except ValueError:
        refuse("STEPS %s must be an integer in [1, 1e8], GAP a number in [0, 1e-3] m" % " ".join(args[1:]))
    if not 1 <= steps <= 10 ** 8:
        refuse("STEPS %d is outside [1, 1e8]" % steps)
    if not 0 <= gap <= 1e-3:
        refuse("GAP %g m is outside [0, 1e-3]" % gap)
    return args[0], steps, gap


def main():
    data, steps, gap = parse_args(sys.argv[1:])
    workers = os.environ.get("ESYS_WORKERS", "1")
    if not workers.isdigit() or not 1 <= int(workers) <= 1024:
        refuse("ESYS_WORKERS %s is outside [1, 1024]" % workers)
    workers = int(workers)
    rows = read_atoms(data)
    if not rows:
        refuse("DATA %s has no Atoms section with rows 'id type diameter density x y z'" % data)
    pairs = gap_pairs(rows, gap)
    t0 = time.time()
    sim = build(rows, pairs, workers, 2e-8)
    sys.stderr.write("esys_bonded: set-up %.1f s\n" % (time.time() - t0))
    check = 20
    sim.setNumTimeSteps(2 + check + steps)
    for _ in range(2):
        sim.runTimeStep()
    for _ in range(check):
        sim.runTimeStep()
    moved = largest_displacement(sim)
    wall0, cpu0, wcpu0 = time.time(), time.process_time(), worker_cpu()
    sim.run()  # ESyS' own loop over the remaining STEPS steps
    wall, cpu, wcpu = time.time() - wall0, time.process_time() - cpu0, worker_cpu() - wcpu0
    print("ESYS BrittleBeam: %d spheres, %d bonds, %d workers, %d steps, loop %.3f s, "
          "%.3f us/part-step, worker cpu %.3f s, master cpu %.3f s, worker peak %.1f MB, "
          "largest displacement after %d steps %.3g m, master peak %.1f MB"
          % (len(rows), len(pairs), workers, steps, wall, wall / steps / len(rows) * 1e6, wcpu, cpu,
             worker_peak_kb() / 1024, 2 + check, moved, peak_kb('self') / 1024))
    sys.stdout.flush()


main()
