"""Python binding of the fillerpack C ABI (capi/fillerpack.h), standard library only.

    import fillerpack
    with fillerpack.Simulation.from_scene("cubes.scene") as sim:
        sim.run(1000)
        print(sim.step, sim.packing_fraction, sim.state_hash_hex)

The shared library is looked up, on first use, as:
  1. the path in the environment variable FILLERPACK_LIB,
  2. ctypes.util.find_library("fillerpack"),
  3. libfillerpack.so / .dylib / fillerpack.dll next to this file;
or explicitly with load_library(path). Its ABI version must equal FPK_ABI_VERSION.

numpy is optional: when it can be imported, array arguments may be numpy arrays and the state getters return
numpy arrays shaped (n, 3) / (n, 4); without it (or with USE_NUMPY = False) they return flat lists of floats
(x0, y0, z0, x1, ...), and array arguments may be any flat or nested sequence of numbers (list, tuple,
array('d'), ...).

Every status other than FPK_OK raises a FillerpackError subclass carrying the status and fpk_last_error().
"""

import ctypes
import ctypes.util
import operator
import os
import sys
import threading

try:  # optional
    import numpy as _np
except ImportError:  # pragma: no cover - depends on the host
    _np = None

__all__ = [
    "FPK_ABI_VERSION", "FPK_OK", "FPK_ERR_NULL", "FPK_ERR_INVALID", "FPK_ERR_IO", "FPK_ERR_NUMERIC",
    "FPK_ERR_BUFFER_SIZE", "FPK_ERR_STATE", "FPK_CANCELLED", "FPK_ERR_INTERNAL",
    "CUTOFF_GLOBAL", "CUTOFF_PER_PAIR", "SKIN_AUTO", "INTEGRATOR_NO_SQUISH", "INTEGRATOR_FINCHAM",
    "VOLUME_HULL", "VOLUME_UNION",
    "COMPRESSION_OFF", "COMPRESSION_AUTO", "COMPRESSION_RAMP",
    "PSD_LOG_NORMAL", "PSD_ROSIN_RAMMLER", "PSD_POWER_LAW", "PSD_QUANTILES_LOG_NORMAL",
    "PSD_QUANTILES_ROSIN_RAMMLER", "PSD_TABLE", "SizeClass", "ComponentSample",
    "FillerpackError", "FillerpackNullError", "FillerpackInvalidError", "FillerpackIOError",
    "FillerpackNumericError", "FillerpackBufferSizeError", "FillerpackStateError", "FillerpackCancelled",
    "Cancelled", "FillerpackInternalError", "FillerpackLibraryError",
    "Simulation", "load_library", "library_path", "version", "abi_version", "USE_NUMPY",
]

# ---- constants of capi/fillerpack.h ----
FPK_ABI_VERSION = 1  # the ABI this module is written for

FPK_OK = 0
FPK_ERR_NULL = 1
FPK_ERR_INVALID = 2
FPK_ERR_IO = 3
FPK_ERR_NUMERIC = 4
FPK_ERR_BUFFER_SIZE = 5
FPK_ERR_STATE = 6
FPK_CANCELLED = 7
FPK_ERR_INTERNAL = 99

CUTOFF_GLOBAL = 0
CUTOFF_PER_PAIR = 1
SKIN_AUTO = -1.0
INTEGRATOR_NO_SQUISH = 0
INTEGRATOR_FINCHAM = 1
VOLUME_HULL = 0
VOLUME_UNION = 1
COMPRESSION_OFF = 0   # fpk_sim_set_compression modes
COMPRESSION_AUTO = 1
COMPRESSION_RAMP = 2
# fpk_sim_add_component size-distribution forms; psd holds, by form:
PSD_LOG_NORMAL = 0                # median, geometric standard deviation (> 1)
PSD_ROSIN_RAMMLER = 1             # characteristic size d' (63.2 % finer), spread n
PSD_POWER_LAW = 2                 # d_min, d_max, exponent q
PSD_QUANTILES_LOG_NORMAL = 3      # d10, d50, d90: a log-normal fitted to them
PSD_QUANTILES_ROSIN_RAMMLER = 4   # d10, d50, d90: a Rosin-Rammler fitted to them
PSD_TABLE = 5                     # n + 1 increasing bin edges, then n bin percents summing to 100

_STATUS_NAMES = {
    FPK_OK: "FPK_OK", FPK_ERR_NULL: "FPK_ERR_NULL", FPK_ERR_INVALID: "FPK_ERR_INVALID",
    FPK_ERR_IO: "FPK_ERR_IO", FPK_ERR_NUMERIC: "FPK_ERR_NUMERIC", FPK_ERR_BUFFER_SIZE: "FPK_ERR_BUFFER_SIZE",
    FPK_ERR_STATE: "FPK_ERR_STATE", FPK_CANCELLED: "FPK_CANCELLED", FPK_ERR_INTERNAL: "FPK_ERR_INTERNAL",
}

#: Return numpy arrays from the getters (True when numpy is importable; set False to get flat lists).
USE_NUMPY = _np is not None


# ---- errors ----
class FillerpackError(Exception):
    """A call of the C ABI returned a status other than FPK_OK.

    status: the fpk_status value (an int); message: the text of fpk_last_error() (or of the binding)."""

    def __init__(self, status, message=""):
        super().__init__(status, message)
        self.status = int(status)
        self.message = message

    @property
    def status_name(self):
        return _STATUS_NAMES.get(self.status, "status %d" % self.status)

    def __str__(self):
        return "%s (%s)" % (self.message or "fillerpack call failed", self.status_name)


class FillerpackNullError(FillerpackError, ValueError):
    """FPK_ERR_NULL: a required argument was missing."""


class FillerpackInvalidError(FillerpackError, ValueError):
    """FPK_ERR_INVALID: an argument out of range, NaN or inconsistent."""


class FillerpackIOError(FillerpackError):
    """FPK_ERR_IO: a file could not be read or written, or is corrupt."""


class FillerpackNumericError(FillerpackError, ArithmeticError):
    """FPK_ERR_NUMERIC: the run stopped on a fixed-point overflow or a non-finite value."""


class FillerpackBufferSizeError(FillerpackError):
    """FPK_ERR_BUFFER_SIZE: a buffer was too small (a binding bug if it ever shows)."""


class FillerpackStateError(FillerpackError, RuntimeError):
    """FPK_ERR_STATE: a call out of order (setup after start, observables before start, a closed simulation)."""


class FillerpackCancelled(FillerpackError):
    """FPK_CANCELLED: the progress callback asked to stop. done: the steps run by this call; the state is
    consistent and the simulation can go on."""

    def __init__(self, status, message="", done=0):
        super().__init__(status, message)
        self.done = int(done)


Cancelled = FillerpackCancelled


class FillerpackInternalError(FillerpackError):
    """FPK_ERR_INTERNAL (or an unknown status)."""


class FillerpackLibraryError(ImportError):
    """The shared library could not be found or loaded, lacks a function, or has another ABI version."""


_ERROR_CLASSES = {
    FPK_ERR_NULL: FillerpackNullError,
    FPK_ERR_INVALID: FillerpackInvalidError,
    FPK_ERR_IO: FillerpackIOError,
    FPK_ERR_NUMERIC: FillerpackNumericError,
    FPK_ERR_BUFFER_SIZE: FillerpackBufferSizeError,
    FPK_ERR_STATE: FillerpackStateError,
    FPK_CANCELLED: FillerpackCancelled,
    FPK_ERR_INTERNAL: FillerpackInternalError,
}


def _error(status, message):
    return _ERROR_CLASSES.get(status, FillerpackInternalError)(status, message)


# ---- the library ----
c_int32, c_int64, c_uint64, c_double = ctypes.c_int32, ctypes.c_int64, ctypes.c_uint64, ctypes.c_double
c_char_p, c_void_p = ctypes.c_char_p, ctypes.c_void_p
P = ctypes.POINTER

#: int32_t (*fpk_progress_fn)(int64_t step, void* user)
PROGRESS_FN = ctypes.CFUNCTYPE(c_int32, c_int64, c_void_p)

_SIM = c_void_p  # fpk_sim* (opaque handle)
_STATUS = c_int32  # fpk_status

# name: (restype, argtypes), exactly as declared in capi/fillerpack.h
_PROTOTYPES = {
    "fpk_version": (c_char_p, []),
    "fpk_abi_version": (c_int32, []),
    "fpk_last_error": (c_char_p, []),
    # creation
    "fpk_sim_create": (_STATUS, [P(_SIM)]),
    "fpk_sim_from_scene": (_STATUS, [c_char_p, P(_SIM)]),
    "fpk_sim_from_checkpoint": (_STATUS, [c_char_p, c_int32, P(_SIM)]),
    "fpk_sim_destroy": (None, [_SIM]),
    # setup
    "fpk_sim_add_sphere_type": (_STATUS, [_SIM, c_char_p, c_double, c_double, c_double, P(c_int32)]),
    "fpk_sim_add_sphere_template": (_STATUS, [_SIM, c_int32, P(c_int32)]),
    "fpk_sim_add_cube_template": (_STATUS, [_SIM, c_int32, c_int32, c_int32, c_double, P(c_int32)]),
    "fpk_sim_add_shape_template": (_STATUS, [_SIM, c_char_p, c_int32, c_int32, c_double, P(c_int32)]),
    "fpk_sim_add_template": (_STATUS, [_SIM, c_int64, P(c_double), P(c_int32), c_double, P(c_int32)]),
    "fpk_sim_add_bodies": (_STATUS, [_SIM, c_int32, c_int64, P(c_double), P(c_double)]),
    "fpk_sim_place_on_lattice": (_STATUS, [_SIM, P(c_int64), c_int64, c_double, c_int32]),
    # blends
    "fpk_sim_add_component": (_STATUS, [_SIM, c_char_p, c_int32, c_int32, P(c_double), c_int64, c_double,
                                        c_double, c_double, P(c_int32)]),
    "fpk_sim_set_blend": (_STATUS, [_SIM, c_int64, c_int32, c_double, c_double, c_int32, c_double]),
    "fpk_sim_component_count": (_STATUS, [_SIM, P(c_int32)]),
    "fpk_sim_component_class_count": (_STATUS, [_SIM, c_int32, P(c_int64)]),
    "fpk_sim_component_class": (_STATUS, [_SIM, c_int32, c_int64, P(c_double), P(c_int64), P(c_double),
                                          P(c_double), P(c_int32)]),
    "fpk_sim_component_sample": (_STATUS, [_SIM, c_int32, P(c_double), P(c_double), P(c_double), P(c_double)]),
    "fpk_sim_set_box": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_exponent": (_STATUS, [_SIM, c_int32]),
    "fpk_sim_set_temperature": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_kappa": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_pressure_star": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_beta_pressure": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_constant_volume": (_STATUS, [_SIM]),
    "fpk_sim_set_timestep": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_tau_p": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_seed": (_STATUS, [_SIM, c_uint64]),
    "fpk_sim_set_cutoff": (_STATUS, [_SIM, c_int32, c_double]),
    "fpk_sim_set_integrator": (_STATUS, [_SIM, c_int32]),
    "fpk_sim_set_skin": (_STATUS, [_SIM, c_double]),
    "fpk_sim_set_volume_convention": (_STATUS, [_SIM, c_int32]),
    "fpk_sim_set_compression": (_STATUS, [_SIM, c_int32, c_int64]),
    "fpk_sim_set_threads": (_STATUS, [_SIM, c_int32]),
    "fpk_sim_start": (_STATUS, [_SIM]),
    # running
    "fpk_sim_run": (_STATUS, [_SIM, c_int64]),
    "fpk_sim_run_with_progress": (_STATUS, [_SIM, c_int64, c_int64, PROGRESS_FN, c_void_p, P(c_int64)]),
    # state
    "fpk_sim_counts": (_STATUS, [_SIM, P(c_int64), P(c_int64)]),
    "fpk_sim_get_centres": (_STATUS, [_SIM, P(c_double), c_int64]),
    "fpk_sim_get_orientations": (_STATUS, [_SIM, P(c_double), c_int64]),
    "fpk_sim_get_momenta": (_STATUS, [_SIM, P(c_double), c_int64]),
    "fpk_sim_get_angular_momenta": (_STATUS, [_SIM, P(c_double), c_int64]),
    "fpk_sim_get_sphere_positions": (_STATUS, [_SIM, P(c_double), c_int64]),
    "fpk_sim_get_body_templates": (_STATUS, [_SIM, P(c_int32), c_int64]),
    "fpk_sim_template_volumes": (_STATUS, [_SIM, c_int32, P(c_double), P(c_double)]),
    # observables
    "fpk_sim_step": (_STATUS, [_SIM, P(c_int64)]),
    "fpk_sim_volume": (_STATUS, [_SIM, P(c_double)]),
    "fpk_sim_packing_fraction": (_STATUS, [_SIM, P(c_double)]),
    "fpk_sim_pressure_star": (_STATUS, [_SIM, P(c_double)]),
    "fpk_sim_beta_pressure": (_STATUS, [_SIM, P(c_double)]),
    "fpk_sim_temperature": (_STATUS, [_SIM, P(c_double), P(c_double)]),
    "fpk_sim_state_hash": (_STATUS, [_SIM, P(c_uint64)]),
    # files
    "fpk_sim_save_checkpoint": (_STATUS, [_SIM, c_char_p]),
}


class _Lib:
    """The loaded library: one attribute per C function, prototypes set."""

    def __init__(self, cdll, path):
        self.cdll = cdll
        self.path = path
        missing = []
        for name, (restype, argtypes) in _PROTOTYPES.items():
            try:
                fn = getattr(cdll, name)
            except AttributeError:
                missing.append(name)
                continue
            fn.restype = restype
            fn.argtypes = argtypes
            setattr(self, name, fn)
        if missing:
            raise FillerpackLibraryError("fillerpack library %s lacks %s" % (path, ", ".join(missing)))
        abi = int(self.fpk_abi_version())
        if abi != FPK_ABI_VERSION:
            raise FillerpackLibraryError(
                "fillerpack library %s has ABI version %d, but this module needs %d (FPK_ABI_VERSION); "
                "use a matching library or module" % (path, abi, FPK_ABI_VERSION))


_lib_lock = threading.Lock()
_lib = None


def _candidates_next_to_module():
    here = os.path.dirname(os.path.abspath(__file__))
    if sys.platform == "darwin":
        names = ["libfillerpack.dylib", "libfillerpack.%d.dylib" % FPK_ABI_VERSION]
    elif os.name == "nt":
        names = ["fillerpack.dll", "libfillerpack.dll"]
    else:
        names = ["libfillerpack.so", "libfillerpack.so.%d" % FPK_ABI_VERSION]
    return [os.path.join(here, n) for n in names]


def load_library(path=None):
    """Load the shared library (once; later calls return the loaded one) and check its ABI version.

    path: a file to load; None looks in FILLERPACK_LIB, find_library('fillerpack'), then next to this module.
    Raises FillerpackLibraryError with what was tried when nothing loads."""
    global _lib
    with _lib_lock:
        if _lib is not None:
            if path is not None and os.path.abspath(path) != os.path.abspath(_lib.path):
                raise FillerpackLibraryError("fillerpack library already loaded from %s" % _lib.path)
            return _lib
        tried = []
        if path is None:
            env = os.environ.get("FILLERPACK_LIB")
            if env:
                path = env
                tried.append("FILLERPACK_LIB=%s" % env)
        if path is not None:  # an explicit choice: never fall back to another library silently
            try:
                cdll = ctypes.CDLL(path)
            except OSError as e:
                raise FillerpackLibraryError("cannot load the fillerpack library %s: %s" % (path, e)) from e
            _lib = _Lib(cdll, path)
            return _lib
        found = ctypes.util.find_library("fillerpack")
        tried.append("find_library('fillerpack') -> %s" % found)
        errors = []
        for cand in ([found] if found else []) + [c for c in _candidates_next_to_module() if os.path.exists(c)]:
            try:
                cdll = ctypes.CDLL(cand)
            except OSError as e:
                errors.append("%s: %s" % (cand, e))
                continue
            _lib = _Lib(cdll, cand)
            return _lib
        tried.append("next to the module: %s" % ", ".join(_candidates_next_to_module()))
        raise FillerpackLibraryError(
            "fillerpack shared library not found; set FILLERPACK_LIB to its path (e.g. "
            "build/capi/libfillerpack.so). Tried: %s%s"
            % ("; ".join(tried), ("; errors: " + "; ".join(errors)) if errors else ""))


def _L():
    return _lib if _lib is not None else load_library()


def library_path():
    """The path or name the library was loaded from."""
    return _L().path


def version():
    """"MAJOR.MINOR.PATCH" of the loaded library."""
    return _L().fpk_version().decode("utf-8", "replace")


def abi_version():
    """The ABI version of the loaded library (equal to FPK_ABI_VERSION once loaded)."""
    return int(_L().fpk_abi_version())


def _last_error(lib):
    msg = lib.fpk_last_error()
    return msg.decode("utf-8", "replace") if msg else ""


def _check(lib, status):
    status = int(status)
    if status != FPK_OK:
        raise _error(status, _last_error(lib))


# ---- argument conversion (ctypes wraps out-of-range integers silently: check first) ----
_I32 = (-(1 << 31), (1 << 31) - 1)
_I64 = (-(1 << 63), (1 << 63) - 1)
_U64 = (0, (1 << 64) - 1)


def _int(fn, name, value, bounds):
    try:
        v = operator.index(value)
    except TypeError:
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s must be an integer, not %s"
                                     % (fn, name, type(value).__name__)) from None
    if not bounds[0] <= v <= bounds[1]:
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s = %d is out of range" % (fn, name, v))
    return v


def _float(fn, name, value):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s must be a number, not %r"
                                     % (fn, name, value)) from None


def _path(fn, path):
    try:
        b = os.fsencode(path)
    except TypeError:
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: path must be a str, bytes or os.PathLike, not %s"
                                     % (fn, type(path).__name__)) from None
    return _no_nul(fn, "path", b)


def _no_nul(fn, name, b):
    if b"\0" in b:  # C would see a shorter string
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s holds a NUL character" % (fn, name))
    return b


def _flatten(fn, name, values, width):
    """A flat list of the numbers in values: a flat sequence, or a sequence of rows of `width`."""
    if _np is not None and isinstance(values, _np.ndarray):
        return values.reshape(-1).tolist()
    flat = []
    for item in values:
        if isinstance(item, (str, bytes)):
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s holds a string" % (fn, name))
        try:
            row = list(item)
        except TypeError:
            flat.append(item)
            continue
        if len(row) != width:
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: each row of %s needs %d values, got %d"
                                         % (fn, name, width, len(row)))
        flat.extend(row)
    return flat


def _double_buffer(fn, name, values, width):
    """(ctypes buffer, number of rows) of the doubles in values."""
    if _np is not None and isinstance(values, _np.ndarray):
        arr = _np.ascontiguousarray(values, dtype=_np.float64).reshape(-1)
        if arr.size % width:
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s needs %d values per row, got %d values"
                                         % (fn, name, width, arr.size))
        buf = _empty(c_double, arr.size)
        ctypes.memmove(buf, arr.ctypes.data, arr.nbytes)
        return buf, arr.size // width
    flat = _flatten(fn, name, values, width)
    if len(flat) % width:
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s needs %d values per row, got %d values"
                                     % (fn, name, width, len(flat)))
    try:
        buf = _empty(c_double, len(flat))
        buf[: len(flat)] = [float(v) for v in flat]
    except (TypeError, ValueError):
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s must hold numbers" % (fn, name)) from None
    return buf, len(flat) // width


def _int_buffer(fn, name, values, ctype, bounds):
    if _np is not None and isinstance(values, _np.ndarray):
        values = values.reshape(-1).tolist()
    flat = [_int(fn, name, v, bounds) for v in values]
    buf = _empty(ctype, len(flat))
    buf[: len(flat)] = flat
    return buf, len(flat)


def _empty(ctype, n):
    return (ctype * max(n, 1))()  # never a zero-length array: its address is still valid


def _shaped(buf, n, width):
    """A getter's result: numpy (n, width) (or (n,) for width 1) when enabled, else a flat list."""
    if USE_NUMPY and _np is not None:
        dtype = _np.float64 if buf._type_ is c_double else _np.int32
        arr = _np.ctypeslib.as_array(buf)[: n * width].astype(dtype, copy=True)
        return arr.reshape((n, width)) if width > 1 else arr
    return list(buf[: n * width])


_CUTOFF_NAMES = {"global": CUTOFF_GLOBAL, "per_pair": CUTOFF_PER_PAIR, "per-pair": CUTOFF_PER_PAIR}
_VOLUME_NAMES = {"hull": VOLUME_HULL, "union": VOLUME_UNION}
_INTEGRATOR_NAMES = {"no_squish": INTEGRATOR_NO_SQUISH, "no-squish": INTEGRATOR_NO_SQUISH,
                     "fincham": INTEGRATOR_FINCHAM}
_COMPRESSION_NAMES = {"off": COMPRESSION_OFF, "auto": COMPRESSION_AUTO, "ramp": COMPRESSION_RAMP}
# The scene format's names (docs/scene-format.md, "Blends") and the C constants' spellings.
_PSD_NAMES = {"lognormal": PSD_LOG_NORMAL, "log_normal": PSD_LOG_NORMAL,
              "rosin_rammler": PSD_ROSIN_RAMMLER, "rosin-rammler": PSD_ROSIN_RAMMLER,
              "power_law": PSD_POWER_LAW, "power-law": PSD_POWER_LAW,
              "quantiles_lognormal": PSD_QUANTILES_LOG_NORMAL, "quantiles_log_normal": PSD_QUANTILES_LOG_NORMAL,
              "quantiles_rosin_rammler": PSD_QUANTILES_ROSIN_RAMMLER, "table": PSD_TABLE}
# The number of psd values each form takes (the table's, 2n + 1, is checked apart).
_PSD_LENGTHS = {PSD_LOG_NORMAL: (2, "median, geometric standard deviation"),
                PSD_ROSIN_RAMMLER: (2, "characteristic size, spread"),
                PSD_POWER_LAW: (3, "d_min, d_max, exponent"),
                PSD_QUANTILES_LOG_NORMAL: (3, "d10, d50, d90"),
                PSD_QUANTILES_ROSIN_RAMMLER: (3, "d10, d50, d90")}


def _named(fn, name, value, names):
    if isinstance(value, str):
        try:
            return names[value.lower()]
        except KeyError:
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %s %r is not one of %s"
                                         % (fn, name, value, ", ".join(sorted(names)))) from None
    return _int(fn, name, value, _I32)


def _psd_values(fn, form, psd):
    """(ctypes buffer, length) of a size distribution's values, its length checked against the form's.

    A table may be given flat (edges, then percents) or as the pair (edges, percents)."""
    if form == PSD_TABLE and isinstance(psd, (tuple, list)) and len(psd) == 2 and \
            all(not isinstance(p, (str, bytes)) and hasattr(p, "__len__") for p in psd):
        psd = list(psd[0]) + list(psd[1])
    if isinstance(psd, (str, bytes)) or not hasattr(psd, "__iter__"):
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: psd must be a sequence of numbers, not %s"
                                     % (fn, type(psd).__name__))
    buf, n = _double_buffer(fn, "psd", psd, 1)
    if form in _PSD_LENGTHS:
        want, what = _PSD_LENGTHS[form]
        if n != want:
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: psd has %d values, but form %d takes %d (%s)"
                                         % (fn, n, form, want, what))
    elif form == PSD_TABLE and (n < 3 or n % 2 == 0):
        raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: psd has %d values, but a table of n bins takes n + 1 "
                                     "edges and n percents (2n + 1 values, n >= 1)" % (fn, n))
    return buf, n  # an unknown form goes to the library, which names it


class SizeClass(tuple):
    """One size class of a blend component's sample (Simulation.component_classes), finest first: diameter
    (the bodies' equivalent-volume sphere diameter), bodies (their number), share_asked (the distribution's
    volume share for the class), share_given (the share the sample gives it), templ (the template its bodies
    use, -1 for a class that rounded to no body)."""

    __slots__ = ()
    _fields = ("diameter", "bodies", "share_asked", "share_given", "templ")

    def __new__(cls, diameter, bodies, share_asked, share_given, templ):
        return tuple.__new__(cls, (diameter, bodies, share_asked, share_given, templ))

    diameter = property(lambda self: self[0])
    bodies = property(lambda self: self[1])
    share_asked = property(lambda self: self[2])
    share_given = property(lambda self: self[3])
    templ = property(lambda self: self[4])

    def __repr__(self):
        return "SizeClass(diameter=%r, bodies=%r, share_asked=%r, share_given=%r, templ=%r)" % tuple(self)


class ComponentSample(tuple):
    """How a blend component was sampled (Simulation.component_sample): fine_tail and coarse_tail (the volume
    shares of its distribution left out below and above its classes), ks_distance (the Kolmogorov-Smirnov
    distance of the sample to the distribution's volume CDF), volume_share (the component's share of the
    sample's solid volume)."""

    __slots__ = ()
    _fields = ("fine_tail", "coarse_tail", "ks_distance", "volume_share")

    def __new__(cls, fine_tail, coarse_tail, ks_distance, volume_share):
        return tuple.__new__(cls, (fine_tail, coarse_tail, ks_distance, volume_share))

    fine_tail = property(lambda self: self[0])
    coarse_tail = property(lambda self: self[1])
    ks_distance = property(lambda self: self[2])
    volume_share = property(lambda self: self[3])

    def __repr__(self):
        return "ComponentSample(fine_tail=%r, coarse_tail=%r, ks_distance=%r, volume_share=%r)" % tuple(self)


# ---- the simulation ----
class Simulation:
    """One fillerpack simulation (an fpk_sim handle).

    Simulation() starts an empty setup; Simulation.from_scene(path) and Simulation.from_checkpoint(path) give
    one that is already started. Setup calls are allowed until start() (or the first run()); they then raise
    FillerpackStateError. close() (or leaving a `with` block, or garbage collection) destroys the handle once.
    A Simulation is not thread-safe: use one from one thread at a time."""

    def __init__(self):
        self._lib = _L()
        self._h = None
        self._running = False
        out = c_void_p()
        _check(self._lib, self._lib.fpk_sim_create(ctypes.byref(out)))
        self._h = out.value

    @classmethod
    def _adopt(cls, lib, handle):
        self = cls.__new__(cls)
        self._lib = lib
        self._h = handle
        self._running = False
        return self

    @classmethod
    def from_scene(cls, path):
        """A started simulation built from a scene file."""
        lib = _L()
        out = c_void_p()
        _check(lib, lib.fpk_sim_from_scene(_path("from_scene", path), ctypes.byref(out)))
        return cls._adopt(lib, out.value)

    @classmethod
    def from_checkpoint(cls, path, threads=0):
        """A started simulation restored from a checkpoint; threads <= 0 keeps the saved thread count."""
        lib = _L()
        out = c_void_p()
        _check(lib, lib.fpk_sim_from_checkpoint(_path("from_checkpoint", path),
                                                _int("from_checkpoint", "threads", threads, _I32),
                                                ctypes.byref(out)))
        return cls._adopt(lib, out.value)

    # -- life --
    def close(self):
        """Destroy the C simulation (idempotent). Not allowed from inside a progress callback of its run."""
        if getattr(self, "_running", False):
            raise FillerpackStateError(FPK_ERR_STATE, "Simulation.close: called during run()")
        h, self._h = getattr(self, "_h", None), None
        if h:
            self._lib.fpk_sim_destroy(h)

    @property
    def closed(self):
        return not self._h

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        self.close()
        return False

    def __del__(self):
        try:
            if not getattr(self, "_running", False):
                self.close()
        except Exception:  # interpreter shutdown: nothing sensible left to do
            pass

    def __repr__(self):
        if self.closed:
            return "<fillerpack.Simulation closed>"
        try:
            return "<fillerpack.Simulation step %d, %d bodies>" % (self.step, self.counts()[0])
        except FillerpackError:
            return "<fillerpack.Simulation (not started)>"

    def _handle(self, fn):
        if not self._h:
            raise FillerpackStateError(FPK_ERR_STATE, "Simulation.%s: the simulation is closed" % fn)
        return self._h

    def _call(self, fn, cname, *args):
        h = self._handle(fn)
        _check(self._lib, getattr(self._lib, cname)(h, *args))

    # -- setup --
    def add_sphere_type(self, name, sigma, epsilon, mass):
        """Add a sphere type, phi(r) = epsilon (sigma / r)^n; returns its index (0, 1, ...)."""
        if not isinstance(name, (str, bytes)):
            raise FillerpackInvalidError(FPK_ERR_INVALID, "add_sphere_type: name must be a str")
        out = c_int32()
        self._call("add_sphere_type", "fpk_sim_add_sphere_type",
                   _no_nul("add_sphere_type", "name", name.encode("utf-8") if isinstance(name, str) else name),
                   _float("add_sphere_type", "sigma", sigma), _float("add_sphere_type", "epsilon", epsilon),
                   _float("add_sphere_type", "mass", mass), ctypes.byref(out))
        return out.value

    def add_sphere_template(self, type):
        """A free sphere of a type; returns the template index."""
        out = c_int32()
        self._call("add_sphere_template", "fpk_sim_add_sphere_template",
                   _int("add_sphere_template", "type", type, _I32), ctypes.byref(out))
        return out.value

    def add_cube_template(self, type, per_edge, hollow=True, spacing=0.0):
        """A cube of per_edge^3 sites (hollow: surface only), site spacing (0 = automatic); returns the index."""
        out = c_int32()
        self._call("add_cube_template", "fpk_sim_add_cube_template",
                   _int("add_cube_template", "type", type, _I32),
                   _int("add_cube_template", "per_edge", per_edge, _I32), 1 if hollow else 0,
                   _float("add_cube_template", "spacing", spacing), ctypes.byref(out))
        return out.value

    def add_shape_template(self, shape, type, k, spacing=0.0):
        """A shape-library template (docs/shapes.md): shape "rod", "platelet_square", "platelet_hex",
        "tetrahedron" or "octahedron", k spheres per edge (rings for platelet_hex), spacing 0 = automatic;
        returns the index."""
        fn = "add_shape_template"
        if not isinstance(shape, str):
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: argument 'shape' must be a str" % fn)
        name = shape.encode("utf-8")
        _no_nul(fn, "shape", name)
        out = c_int32()
        self._call(fn, "fpk_sim_add_shape_template", name, _int(fn, "type", type, _I32), _int(fn, "k", k, _I32),
                   _float(fn, "spacing", spacing), ctypes.byref(out))
        return out.value

    def add_template(self, positions, types, particle_volume=0.0):
        """Any rigid cluster: positions (n, 3) (or 3n flat), types (n); particle_volume 0 = unknown."""
        fn = "add_template"
        pos, n = _double_buffer(fn, "positions", positions, 3)
        typ, nt = _int_buffer(fn, "types", types, c_int32, _I32)
        if nt != n:
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %d positions but %d types" % (fn, n, nt))
        out = c_int32()
        self._call(fn, "fpk_sim_add_template", n, pos, typ, _float(fn, "particle_volume", particle_volume),
                   ctypes.byref(out))
        return out.value

    def add_bodies(self, templ, centres, orientations=None):
        """Bodies of a template at centres (n, 3) with orientations (n, 4) as (w, x, y, z), None = identity."""
        fn = "add_bodies"
        cen, n = _double_buffer(fn, "centres", centres, 3)
        ori = None
        if orientations is not None:
            ori, no = _double_buffer(fn, "orientations", orientations, 4)
            if no != n:
                raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: %d centres but %d orientations" % (fn, n, no))
        self._call(fn, "fpk_sim_add_bodies", _int(fn, "templ", templ, _I32), n, cen, ori)

    def place_on_lattice(self, counts, spacing=0.0, random_orientations=False):
        """Replace all bodies: counts[k] bodies of template k on a simple cubic lattice; sets the box."""
        fn = "place_on_lattice"
        buf, n = _int_buffer(fn, "counts", counts, c_int64, _I64)
        self._call(fn, "fpk_sim_place_on_lattice", buf, n, _float(fn, "spacing", spacing),
                   1 if random_orientations else 0)

    # -- blends (docs/scene-format.md, "Blends") --
    def add_component(self, name, templ, psd_form, psd, volume_fraction=0.0, mass_fraction=0.0, density=0.0):
        """A component of the blend: template templ's particle (at its sphere types' own size) with a size
        distribution, its amount a volume fraction of the solids or a mass fraction (with density); give one
        fraction, the other 0. Returns the component's index (0, 1, ...).

        psd_form: "lognormal", "rosin_rammler", "power_law", "quantiles_lognormal", "quantiles_rosin_rammler",
        "table" or a PSD_* constant; psd: its values (see the PSD_* constants), for "table" the n + 1 edges then
        the n percents, flat or as (edges, percents). Template templ itself gets no bodies: the size classes get
        scaled copies of it. Sizes are equivalent-volume sphere diameters in the internal length unit."""
        fn = "add_component"
        if not isinstance(name, (str, bytes)):
            raise FillerpackInvalidError(FPK_ERR_INVALID, "%s: name must be a str" % fn)
        bname = _no_nul(fn, "name", name.encode("utf-8") if isinstance(name, str) else name)
        templ = _int(fn, "templ", templ, _I32)
        form = _named(fn, "psd_form", psd_form, _PSD_NAMES)
        buf, n = _psd_values(fn, form, psd)
        out = c_int32()
        self._call(fn, "fpk_sim_add_component", bname, templ, form, buf, n,
                   _float(fn, "volume_fraction", volume_fraction), _float(fn, "mass_fraction", mass_fraction),
                   _float(fn, "density", density), ctypes.byref(out))
        return out.value

    def set_blend(self, bodies, classes=0, fine_tail=0.005, coarse_tail=0.005, keep_fine_tail=False,
                  start_packing_fraction=0.0):
        """Sample the components into `bodies` bodies at start, `classes` size classes per component (0 =
        auto), leaving out the volume shares fine_tail and coarse_tail (0..0.2); the fine cut is raised when the
        bodies cannot hold the coarsest class, unless keep_fine_tail. The bodies start at random places at
        packing fraction start_packing_fraction (0 = 0.1): a blend is its own start (place_on_lattice and
        add_bodies then raise FillerpackStateError). Per-pair cutoffs are the caller's choice (set_cutoff)."""
        fn = "set_blend"
        self._call(fn, "fpk_sim_set_blend", _int(fn, "bodies", bodies, _I64), _int(fn, "classes", classes, _I32),
                   _float(fn, "fine_tail", fine_tail), _float(fn, "coarse_tail", coarse_tail),
                   1 if keep_fine_tail else 0, _float(fn, "start_packing_fraction", start_packing_fraction))

    def component_count(self):
        """The number of components sampled (after start; a scene's too)."""
        out = c_int32()
        self._call("component_count", "fpk_sim_component_count", ctypes.byref(out))
        return out.value

    def component_class_count(self, component):
        """The number of size classes of a component's sample (after start)."""
        fn = "component_class_count"
        out = c_int64()
        self._call(fn, "fpk_sim_component_class_count", _int(fn, "component", component, _I32), ctypes.byref(out))
        return out.value

    def component_class(self, component, cls):
        """Size class cls (0 = finest) of a component's sample, a SizeClass (after start)."""
        fn = "component_class"
        d, n, asked, given, templ = c_double(), c_int64(), c_double(), c_double(), c_int32()
        self._call(fn, "fpk_sim_component_class", _int(fn, "component", component, _I32), _int(fn, "cls", cls, _I64),
                   ctypes.byref(d), ctypes.byref(n), ctypes.byref(asked), ctypes.byref(given), ctypes.byref(templ))
        return SizeClass(d.value, n.value, asked.value, given.value, templ.value)

    def component_classes(self, component):
        """Every size class of a component's sample, finest first: a list of SizeClass (after start)."""
        return [self.component_class(component, k) for k in range(self.component_class_count(component))]

    def component_sample(self, component):
        """A ComponentSample (fine_tail, coarse_tail, ks_distance, volume_share) of a component (after start)."""
        fn = "component_sample"
        fine, coarse, ks, share = c_double(), c_double(), c_double(), c_double()
        self._call(fn, "fpk_sim_component_sample", _int(fn, "component", component, _I32), ctypes.byref(fine),
                   ctypes.byref(coarse), ctypes.byref(ks), ctypes.byref(share))
        return ComponentSample(fine.value, coarse.value, ks.value, share.value)

    def set_box(self, side):
        self._call("set_box", "fpk_sim_set_box", _float("set_box", "side", side))

    def set_exponent(self, n):
        self._call("set_exponent", "fpk_sim_set_exponent", _int("set_exponent", "n", n, _I32))

    def set_temperature(self, kT):
        self._call("set_temperature", "fpk_sim_set_temperature", _float("set_temperature", "kT", kT))

    def set_kappa(self, kappa):
        self._call("set_kappa", "fpk_sim_set_kappa", _float("set_kappa", "kappa", kappa))

    def set_pressure_star(self, p_star):
        self._call("set_pressure_star", "fpk_sim_set_pressure_star",
                   _float("set_pressure_star", "p_star", p_star))

    def set_beta_pressure(self, beta_p):
        self._call("set_beta_pressure", "fpk_sim_set_beta_pressure",
                   _float("set_beta_pressure", "beta_p", beta_p))

    def set_constant_volume(self):
        self._call("set_constant_volume", "fpk_sim_set_constant_volume")

    def set_timestep(self, dt):
        self._call("set_timestep", "fpk_sim_set_timestep", _float("set_timestep", "dt", dt))

    def set_tau_p(self, tau_p):
        self._call("set_tau_p", "fpk_sim_set_tau_p", _float("set_tau_p", "tau_p", tau_p))

    def set_seed(self, seed):
        self._call("set_seed", "fpk_sim_set_seed", _int("set_seed", "seed", seed, _U64))

    def set_cutoff(self, mode, r_cut=0.0):
        """mode: CUTOFF_GLOBAL / 'global' (r_cut, 0 = 2 x the largest diameter) or CUTOFF_PER_PAIR / 'per_pair'."""
        self._call("set_cutoff", "fpk_sim_set_cutoff", _named("set_cutoff", "mode", mode, _CUTOFF_NAMES),
                   _float("set_cutoff", "r_cut", r_cut))

    def set_integrator(self, integrator):
        """INTEGRATOR_NO_SQUISH / 'no_squish' (default) or INTEGRATOR_FINCHAM / 'fincham'."""
        self._call("set_integrator", "fpk_sim_set_integrator",
                   _named("set_integrator", "integrator", integrator, _INTEGRATOR_NAMES))

    def set_compression(self, mode, steps=0):
        """COMPRESSION_AUTO / 'auto' (default), COMPRESSION_RAMP / 'ramp' or COMPRESSION_OFF / 'off'; steps is the
        ramp length (0 = 20 tau_p / dt)."""
        self._call("set_compression", "fpk_sim_set_compression",
                   _named("set_compression", "mode", mode, _COMPRESSION_NAMES),
                   _int("set_compression", "steps", steps, _I64))

    def set_skin(self, skin):
        """A length (default 0.3), or SKIN_AUTO / 'auto': the fastest of 0.3 to 0.8 x the smallest contact length,
        timed in the run's first steps (the skin never changes a result)."""
        if isinstance(skin, str) and skin == "auto":
            skin = SKIN_AUTO
        self._call("set_skin", "fpk_sim_set_skin", _float("set_skin", "skin", skin))

    def set_volume_convention(self, convention):
        """VOLUME_HULL / 'hull' (default, l^3 for a cube) or VOLUME_UNION / 'union': cube and shape templates."""
        self._call("set_volume_convention", "fpk_sim_set_volume_convention",
                   _named("set_volume_convention", "convention", convention, _VOLUME_NAMES))

    def set_threads(self, threads):
        """1..1024, at any time (threads never change results)."""
        self._call("set_threads", "fpk_sim_set_threads", _int("set_threads", "threads", threads, _I32))

    def start(self):
        """Validate and freeze the setup, draw the momenta, compute the first forces."""
        self._call("start", "fpk_sim_start")

    # -- running --
    def run(self, steps, progress=None, every=1):
        """Run `steps` steps; returns the number of steps run.

        progress(step) is called every `every` steps with the simulation's completed step count; a true return
        value stops the run, which then raises FillerpackCancelled (its .done: the steps run). An exception
        raised by progress also stops the run (it never unwinds through C) and is re-raised here; the
        simulation stays consistent and usable either way."""
        fn = "run"
        h = self._handle(fn)
        steps = _int(fn, "steps", steps, _I64)
        if self._running:
            raise FillerpackStateError(FPK_ERR_STATE, "Simulation.run: called from inside a progress callback")
        if progress is None:
            self._running = True
            try:
                _check(self._lib, self._lib.fpk_sim_run(h, steps))
            finally:
                self._running = False
            return steps
        if not callable(progress):
            raise FillerpackInvalidError(FPK_ERR_INVALID, "run: progress must be callable or None")
        every = _int(fn, "every", every, _I64)
        raised = []

        def trampoline(step, _user):
            if raised:
                return 1
            try:
                return 1 if progress(step) else 0
            except BaseException as e:  # noqa: B902 - KeyboardInterrupt too: never across the C frames
                raised.append(e)
                return 1

        cb = PROGRESS_FN(trampoline)  # kept alive for the whole call by this local
        done = c_int64(0)
        self._running = True
        try:
            status = int(self._lib.fpk_sim_run_with_progress(h, steps, every, cb, None, ctypes.byref(done)))
            message = _last_error(self._lib) if status != FPK_OK else ""
        finally:
            self._running = False
        if raised:
            exc = raised[0]
            raised.clear()
            try:
                raise exc
            finally:
                exc = None
        if status == FPK_CANCELLED:
            raise FillerpackCancelled(status, message or "run: cancelled by the progress callback", done.value)
        if status != FPK_OK:
            raise _error(status, message)
        return done.value

    # -- state --
    def counts(self):
        """(number of bodies, number of spheres). Like all state getters: after start."""
        bodies, spheres = c_int64(), c_int64()
        self._call("counts", "fpk_sim_counts", ctypes.byref(bodies), ctypes.byref(spheres))
        return bodies.value, spheres.value

    def _get(self, fn, cname, ctype, width, per_sphere=False):
        bodies, spheres = self.counts()
        n = spheres if per_sphere else bodies
        buf = _empty(ctype, n * width)
        self._call(fn, cname, buf, n * width)
        return _shaped(buf, n, width)

    def get_centres(self):
        """Body centres, wrapped into the box: (n, 3)."""
        return self._get("get_centres", "fpk_sim_get_centres", c_double, 3)

    def get_orientations(self):
        """Unit quaternions (w, x, y, z), principal frame -> box frame: (n, 4)."""
        return self._get("get_orientations", "fpk_sim_get_orientations", c_double, 4)

    def get_momenta(self):
        """Linear momenta: (n, 3)."""
        return self._get("get_momenta", "fpk_sim_get_momenta", c_double, 3)

    def get_angular_momenta(self):
        """Box-frame angular momenta (zero for free spheres): (n, 3)."""
        return self._get("get_angular_momenta", "fpk_sim_get_angular_momenta", c_double, 3)

    def get_sphere_positions(self):
        """Sphere centres in body order, each body unwrapped around its centre: (n_spheres, 3)."""
        return self._get("get_sphere_positions", "fpk_sim_get_sphere_positions", c_double, 3, per_sphere=True)

    def get_body_templates(self):
        """The template index of each body: (n,) int32 (or a list of ints)."""
        return self._get("get_body_templates", "fpk_sim_get_body_templates", c_int32, 1)

    def template_volumes(self, templ):
        """(offset-hull volume, sphere-union volume) of a template (after start; docs/shapes.md)."""
        fn = "template_volumes"
        hull, union = c_double(), c_double()
        self._call(fn, "fpk_sim_template_volumes", _int(fn, "templ", templ, _I32), ctypes.byref(hull),
                   ctypes.byref(union))
        return hull.value, union.value

    # -- observables --
    def _scalar(self, fn, cname, ctype):
        out = ctype()
        self._call(fn, cname, ctypes.byref(out))
        return out.value

    @property
    def step(self):
        """Completed steps."""
        return self._scalar("step", "fpk_sim_step", c_int64)

    @property
    def volume(self):
        return self._scalar("volume", "fpk_sim_volume", c_double)

    @property
    def packing_fraction(self):
        """xi (NaN where a template's particle volume is unknown)."""
        return self._scalar("packing_fraction", "fpk_sim_packing_fraction", c_double)

    @property
    def pressure_star(self):
        """The instantaneous reduced pressure p*(t)."""
        return self._scalar("pressure_star", "fpk_sim_pressure_star", c_double)

    @property
    def beta_pressure(self):
        """The instantaneous beta p(t)."""
        return self._scalar("beta_pressure", "fpk_sim_beta_pressure", c_double)

    @property
    def temperature(self):
        """(t_trans, t_rot); t_rot is NaN without rotating bodies."""
        tt, tr = c_double(), c_double()
        self._call("temperature", "fpk_sim_temperature", ctypes.byref(tt), ctypes.byref(tr))
        return tt.value, tr.value

    @property
    def state_hash(self):
        """The 64-bit hash of the exact state, as an int."""
        return self._scalar("state_hash", "fpk_sim_state_hash", c_uint64)

    @property
    def state_hash_hex(self):
        """The state hash as 16 lower-case hex digits (the form of tests/golden/*.hash)."""
        return "%016x" % self.state_hash

    # -- files --
    def save_checkpoint(self, path):
        """Write a checkpoint (via path.tmp and a rename: an existing file survives a failed write)."""
        self._call("save_checkpoint", "fpk_sim_save_checkpoint", _path("save_checkpoint", path))

