#!/usr/bin/env python3
# printState.py FILE : every field of a particle file as etc/python/sphState.py reads it, one line a field
# ("name value value ..."; a vector field component after component, as CaseState holds it; reals as repr
# writes them, which reads back exactly), for testStateReader.C to compare with what it wrote.
import dataclasses, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState

state = sphState.read(sys.argv[1])
for field in dataclasses.fields(state):
    if field.name != "path":
        values = np.asarray(getattr(state, field.name))
        print(field.name, *(repr(float(v)) for v in values.T.ravel()))
