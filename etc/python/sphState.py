# The one Python reader of the particle state file (<case>/<time>/particles.bin) that
# libsrc/caseio/StateFile.C writes and reads: the scripts import it instead of parsing the bytes themselves,
# so a change of the format is made here and in StateFile.C only (tests/unit/testStateReader.C checks that
# the two agree). Like StateFile.C it checks the magic, the format version, the sizes and the checksum, and
# rejects a truncated or corrupt file with an error naming it; values come back as float64 (a float run's
# velocity and density held exactly, as in CaseState).
#   import sphState; s = sphState.read("case/0.05/particles.bin"); s.position[:, s.dimension - 1].max()
# Scripts find this folder from their own location, e.g. for tests/*/x.py:
#   sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import dataclasses, os, struct
import numpy as np

fileName = "particles.bin"
formatVersion = 3  # StateFile.C's formatVersion: positions always double, velocity and density in the run's precision, solid depths
depthlessVersion = 2  # the version before the solid depths, still read (every depth 0)

# StateFile.C's struct Header (no padding): magic, version, dimension, precision bytes, bodies, fluid and
# solid counts, time, previous time step, step, payload bytes, checksum.
_header = struct.Struct("<8s4I2Q2dq2Q")
_magic = b"SPHSTATE"


class StateFileError(ValueError):
    """A file that is not a readable particle state; the message names the file."""


@dataclasses.dataclass
class State:
    """One time's particles, the fields of CaseState (libsrc/caseio/CaseState.H) as numpy arrays, one row a particle."""
    path: str
    dimension: int
    precision: int               # bytes of the run's reals: 4 float, 8 double
    time: float
    previousDeltaT: float
    step: int
    position: np.ndarray         # (fluid, dimension) float64
    velocity: np.ndarray         # (fluid, dimension) float64
    density: np.ndarray          # (fluid,) float64
    fluidId: np.ndarray          # (fluid,) int32
    solidPosition: np.ndarray    # (solid, dimension) float64, reference positions
    solidNormal: np.ndarray      # (solid, dimension) float64, unit normals into the fluid
    solidBody: np.ndarray        # (solid,) int32: -1 fixed wall, b >= 0 moving body b
    solidId: np.ndarray          # (solid,) int32
    solidDepth: np.ndarray       # (solid,) float64, depth behind the surface along the normal (0 in version 2)
    bodyHeight: np.ndarray       # (bodies,) float64, each moving body's current height


def _checksum(data):
    """StateFile.C's checksum: FNV-1a, 64 bit, but from StateFile.C's start value 1469598103934665603 (FNV's
    offset basis is 14695981039346656037, one digit longer), which the files carry. About 0.1-0.2 s a
    megabyte in pure Python."""
    h = 1469598103934665603
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xffffffffffffffff
    return h


def read(path):
    """The State in a particle file; StateFileError if it is not one, truncated or corrupt."""
    with open(path, "rb") as f:
        raw = f.read()

    def fail(why):
        raise StateFileError("%s: %s" % (path, why))

    if len(raw) < _header.size or raw[:len(_magic)] != _magic:
        fail("not a particle file (bad or missing header)")
    _, version, dim, prec, bodies, fluid, solid, time, previousDeltaT, step, payloadBytes, checksum = _header.unpack_from(raw)
    if version not in (depthlessVersion, formatVersion):
        fail("particle file format version %d; this reader reads versions %d and %d" % (version, depthlessVersion, formatVersion))
    if dim not in (2, 3) or prec not in (4, 8):
        fail("corrupt particle file header (dimension %d, precision %d bytes)" % (dim, prec))
    if payloadBytes != fluid * (dim * 8 + dim * prec + prec + 4) + solid * (2 * dim * 8 + 8 + (8 if version > depthlessVersion else 0)) + bodies * 8:
        fail("corrupt particle file header (payload size does not match the counts)")
    payload = memoryview(raw)[_header.size:_header.size + payloadBytes]
    if len(payload) != payloadBytes:
        fail("particle file is truncated: %d of %d payload bytes" % (len(payload), payloadBytes))
    if _checksum(payload) != checksum:
        fail("particle file is corrupt (checksum mismatch)")

    # The arrays in StateFile.C's order, each component of a vector field after the other.
    offset = 0
    def take(stored, count, held):
        nonlocal offset
        a = np.frombuffer(payload, dtype=stored, count=count, offset=offset)
        offset += a.nbytes
        return a.astype(held)
    def vectors(stored, count):
        return np.stack([take(stored, count, np.float64) for _ in range(dim)], axis=1)
    real = "<f4" if prec == 4 else "<f8"
    return State(path=path, dimension=dim, precision=prec, time=time, previousDeltaT=previousDeltaT, step=step,
                 position=vectors("<f8", fluid), velocity=vectors(real, fluid), density=take(real, fluid, np.float64),
                 fluidId=take("<i4", fluid, np.int32), solidPosition=vectors("<f8", solid),
                 solidNormal=vectors("<f8", solid), solidBody=take("<i4", solid, np.int32),
                 solidId=take("<i4", solid, np.int32),
                 solidDepth=take("<f8", solid, np.float64) if version > depthlessVersion else np.zeros(solid),
                 bodyHeight=take("<f8", bodies, np.float64))


def timeDirectories(caseDir):
    """(time, directory) of each of the case's time directories holding a particle file, in increasing time:
    the directories sphSolve and the other applications see (listTimes, libsrc/caseio/TimeDirectories.C)."""
    times = []
    for name in os.listdir(caseDir):
        directory = os.path.join(caseDir, name)
        if not (name[:1].isdigit() or name[:1] == "-") or not os.path.isfile(os.path.join(directory, fileName)):
            continue
        try:
            times.append((float(name), directory))
        except ValueError:
            pass
    return sorted(times)
