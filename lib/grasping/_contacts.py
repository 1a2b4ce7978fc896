"""Reading an assembly's contact list into relative-twist maps, shared by kinematics and contact modes."""

from __future__ import annotations

import numpy as np

from ._validate import as_int, as_nonempty_list, as_point_normal, as_vector

__all__ = ["parse_assembly"]


def parse_assembly(num_bodies, contacts):
    """Validate an assembly: returns (d, points, normals, G list, w list) for composite twists.

    G_i maps the composite twist x = (V_1, ..., V_m) to the relative twist V_i - V_j at
    contact i; w_i is the twist of a controlled partner when j = 0 (zero for the ground).
    """
    m = as_int(num_bodies, "num_bodies", minimum=1)
    items = as_nonempty_list(contacts, "contacts", "contact (i, j, point, normal)")
    d = None
    pts, nrm, Gs, ws = [], [], [], []
    for k, c in enumerate(items):
        if not isinstance(c, (tuple, list)) or len(c) not in (4, 5):
            raise ValueError(
                f"contacts[{k}] must be (i, j, point, normal) or (i, j, point, normal, twist_j), got {c!r}"
            )
        i, j = c[0], c[1]
        for name, val, lo in (("i", i, 1), ("j", j, 0)):
            if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or not lo <= val <= m:
                raise ValueError(f"contacts[{k}]: body {name} must be an integer in {lo}..{m}, got {val!r}")
        if i == j:
            raise ValueError(f"contacts[{k}]: a body cannot touch itself (i = j = {i})")
        p, n = as_point_normal(c[2], c[3])
        if d is None:
            d = p.shape[0]
        elif p.shape[0] != d:
            kind = "planar" if d == 2 else "spatial"
            raise ValueError(f"contacts[{k}]: every contact must be {kind} like the first")
        width = 3 if d == 2 else 6
        G = np.zeros((width, width * m))
        G[:, (i - 1) * width:i * width] = np.eye(width)
        if j >= 1:
            G[:, (j - 1) * width:j * width] -= np.eye(width)
        w = np.zeros(width)
        if len(c) == 5 and c[4] is not None:
            if j != 0:
                raise ValueError(f"contacts[{k}]: a partner twist may only be given for j = 0 (a controlled body)")
            w = as_vector(c[4], f"contacts[{k}] twist", sizes=(width,))
        pts.append(p)
        nrm.append(n)
        Gs.append(G)
        ws.append(w)
    return d, np.array(pts), np.array(nrm), Gs, ws
