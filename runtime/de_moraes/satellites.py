"""The satellites of de Moraes et al. (2009), Section 7, and the validated satellite record.

Provenance: /work/shared/seeds/de_moraes_2009.txt, Section 7 ("Type M" and "Type S" orbit data)
and the captions of Tables 1, 3-8 (the inertia sets).  The paper prints moments of inertia in
kg km^2; they are converted here to SI (1 kg km^2 = 1e6 kg m^2).  mu is not printed: the
Earth's GM = 3.986004418e14 m^3/s^2 is used.  What the paper leaves open and is fixed here:
the node h and the argument of perigee g of the orbit (0), the Andoyer angle l1 (0; it only
matters for A != B, see the registry entry dm:l1-cyclic) and the mean anomaly (0: "the
satellites are in the perigee of their orbits").
"""
from __future__ import annotations

import dataclasses
import math

from ..validation import InputError, real_scalar

MU_EARTH = 3.986004418e14           # m^3/s^2
KG_KM2 = 1e6                        # kg m^2 per kg km^2


@dataclasses.dataclass(frozen=True)
class Satellite:
    """A rigid satellite on a fixed Keplerian orbit (SI units, angles in rad).

    A, B, C: principal moments about the body x, y, z axes [kg m^2]; a [m], e [-], i [rad];
    mass [kg] (only the Kepler constant of F0 depends on it); frozen orbit angles l, g, h and
    the Andoyer l1 [rad]; mu [m^3/s^2]."""
    name: str
    A: float
    B: float
    C: float
    a: float
    e: float
    i: float
    mass: float = 1.0
    l: float = 0.0
    g: float = 0.0
    h: float = 0.0
    l1: float = 0.0
    mu: float = MU_EARTH

    def __post_init__(self):
        for f in ("A", "B", "C", "a", "e", "i", "mass", "l", "g", "h", "l1", "mu"):
            object.__setattr__(self, f, real_scalar(f, getattr(self, f)))
        for f in ("A", "B", "C", "a", "mass", "mu"):
            if getattr(self, f) <= 0:
                raise InputError(f"{f} must be positive, got {getattr(self, f)}")
        A, B, C = self.A, self.B, self.C
        for x, y, z, nx, ny, nz in ((A, B, C, "A", "B", "C"), (B, A, C, "B", "A", "C"), (C, A, B, "C", "A", "B")):
            if x > (y + z) * (1 + 1e-12):
                raise InputError(f"triangle inequality {nx} <= {ny} + {nz} violated: {nx} = {x} > {y + z}")
        if not 0.0 <= self.e < 1.0:
            raise InputError(f"e must be in [0, 1) (elliptic orbit), got {self.e}")

    @property
    def mean_motion(self) -> float:
        """n = sqrt(mu / a^3) [rad/s]."""
        return math.sqrt(self.mu / self.a ** 3)

    def orbit_args(self):
        """(l, g, h, a, e, i, A, B, C, mu): the trailing kernel arguments."""
        return (self.l, self.g, self.h, self.a, self.e, self.i, self.A, self.B, self.C, self.mu)

    def replace(self, **kw) -> "Satellite":
        return dataclasses.replace(self, **kw)


def _orbit(kind):
    return {"M": dict(a=6959.64e3, e=0.0167, i=math.radians(31.70), mass=11550.0),
            "S": dict(a=7133.67e3, e=0.00178, i=math.radians(24.99), mass=100.0)}[kind]


#: The inertia sets of Tables 1, 3-8 [kg km^2] and their satellite type.
INERTIA_SETS = {
    1: ("M", 3.9499e-1, 3.9499e-1, 1.0307e-1),
    3: ("S", 1.067e-5, 1.067e-5, 1.3e-5),
    4: ("S", 1.067e-5, 9.855e-6, 1.3e-5),
    5: ("S", 1.233e-5, 1.233e-5, 1.450e-5),
    6: ("S", 1.233e-5, 1.206e-5, 1.05e-5),
    7: ("S", 1.233e-5, 1.204e-5, 1.05e-5),
    8: ("S", 1.5e-6, 1.5e-6, 1.24e-6),
}


def paper_satellite(table: int) -> Satellite:
    """The satellite of Table ``table`` (1, 3-8) in SI units, orbit frozen at perigee."""
    if table not in INERTIA_SETS:
        raise InputError(f"table must be one of {sorted(INERTIA_SETS)}, got {table}")
    kind, A, B, C = INERTIA_SETS[table]
    return Satellite(name=f"Table {table} ({kind} type)", A=A * KG_KM2, B=B * KG_KM2, C=C * KG_KM2, **_orbit(kind))
