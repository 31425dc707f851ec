"""fix lb/spinner for LAMMPS driven from Python (Debian's python3-lammps, LAMMPS 29 Sep 2021).

    from lammps import lammps
    import lbspinner
    lmp = lammps()
    lbspinner.register(lmp)            # now "fix ID group lb/spinner ..." is a fix style
    lmp.file("in.spinner")

Run in parallel with ``mpirun -np N python3 script.py`` (LAMMPS takes MPI_COMM_WORLD from
mpi4py when it is installed). The fix comes from liblbspinner_python.so, built by
``cmake -S python -B build/python && cmake --build build/python`` in the lbspinner checkout;
``register`` inserts it into the fix map of that LAMMPS instance exactly as ``lmp_spinner`` does.
Set LBSPINNER_LIBRARY to use a library elsewhere.
"""

import ctypes
import os

__all__ = ["register", "library_path"]

_LIBRARY_NAME = "liblbspinner_python.so"
_library = None


def library_path():
    """The registration library: $LBSPINNER_LIBRARY, else the one next to this file."""
    return os.environ.get("LBSPINNER_LIBRARY") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), _LIBRARY_NAME)


def _load():
    global _library
    if _library is None:
        path = library_path()
        if not os.path.exists(path):
            raise RuntimeError(
                f"lbspinner: {path} not found; build it in the lbspinner checkout with "
                "'cmake -S python -B build/python && cmake --build build/python' "
                "(or set LBSPINNER_LIBRARY)")
        lib = ctypes.CDLL(path)
        lib.lbspinner_register_fix.argtypes = [ctypes.c_void_p]
        lib.lbspinner_register_fix.restype = None
        lib.lbspinner_lammps_version.argtypes = []
        lib.lbspinner_lammps_version.restype = ctypes.c_int
        _library = lib
    return _library


def register(lmp):
    """Make fix style lb/spinner known to the LAMMPS instance ``lmp`` (lammps.lammps or PyLammps)."""
    inner = getattr(lmp, "lmp", None)
    if inner is not None and not isinstance(inner, ctypes.c_void_p):
        lmp = inner  # PyLammps / IPyLammps hold the lammps.lammps instance as .lmp
    handle = getattr(lmp, "lmp", None)
    if not isinstance(handle, ctypes.c_void_p) or not handle.value:
        raise TypeError("lbspinner.register: expected an open lammps.lammps instance, got "
                        f"{type(lmp).__name__}")
    lib = _load()
    built_for, running = lib.lbspinner_lammps_version(), lmp.version()
    if built_for != running:
        raise RuntimeError(
            f"lbspinner.register: {library_path()} was built for LAMMPS {built_for}, but Python "
            f"runs LAMMPS {running}; rebuild it against that LAMMPS (cmake -S python -DLAMMPS_DIR=...)")
    lib.lbspinner_register_fix(handle)
