"""The Python host test of the C ABI: tools/python/fillerpack.py against the shared library.

Run from this folder with FILLERPACK_LIB (the library), PYTHONPATH (tools/python), FPK_HOSTS_HASH,
FPK_HOSTS_SCENE and FPK_BLEND_SCENE set, as tests/python/tests.cmake does:  python3 -m unittest -v test_host
"""

import ctypes
import math
import os
import re
import shutil
import tempfile
import unittest

import fillerpack
from fillerpack import (FPK_ABI_VERSION, FPK_CANCELLED, FPK_ERR_INVALID, FPK_ERR_IO, FPK_ERR_STATE, Cancelled,
                        FillerpackError, FillerpackInvalidError, FillerpackIOError, FillerpackStateError,
                        Simulation)

HERE = os.path.dirname(os.path.abspath(__file__))
HOSTS_HASH = os.environ.get("FPK_HOSTS_HASH", os.path.join(HERE, "..", "golden", "hosts_100steps.hash"))
HOSTS_SCENE = os.environ.get("FPK_HOSTS_SCENE", os.path.join(HERE, "..", "data", "hosts.scene"))
BLEND_SCENE = os.environ.get("FPK_BLEND_SCENE", os.path.join(HERE, "..", "data", "blend.scene"))

N_CUBES = 8
N_SPHERES = 8
CUBE_SITES = 26  # per_edge 3, hollow


def golden_hash():
    with open(HOSTS_HASH) as f:
        return f.read().strip()


def build_hosts(sim):
    """tests/data/hosts.scene through the setup calls."""
    c = sim.add_sphere_type("c", 1.0, 1.0, 1.0)
    s = sim.add_sphere_type("s", 1.2, 1.0, 1.0)
    cube = sim.add_cube_template(c, 3, True, 0.0)
    sphere = sim.add_sphere_template(s)
    sim.set_exponent(12)
    sim.set_kappa(4.5)
    sim.set_timestep(0.005)
    sim.set_tau_p(5.0)
    sim.set_seed(7)
    sim.set_pressure_star(2.0)
    sim.place_on_lattice([N_CUBES, N_SPHERES], 0.0, True)
    return (c, s), (cube, sphere)


def hosts():
    sim = Simulation()
    build_hosts(sim)
    return sim


def rows(values, width):
    """Getter output (numpy (n, width) or a flat list) as a list of tuples, checking its form."""
    if fillerpack.USE_NUMPY:
        import numpy
        assert isinstance(values, numpy.ndarray), type(values)
        assert values.ndim == 2 and values.shape[1] == width, values.shape
        return [tuple(float(v) for v in r) for r in values]
    assert isinstance(values, list), type(values)
    assert len(values) % width == 0, len(values)
    return [tuple(values[i:i + width]) for i in range(0, len(values), width)]


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


class TestLibrary(unittest.TestCase):
    def test_abi_and_version(self):
        self.assertEqual(fillerpack.abi_version(), FPK_ABI_VERSION)
        self.assertEqual(FPK_ABI_VERSION, 1)
        self.assertRegex(fillerpack.version(), r"^\d+\.\d+\.\d+$")
        self.assertTrue(fillerpack.library_path())

    def test_abi_mismatch_is_refused(self):
        lib = fillerpack.load_library()
        saved = fillerpack.FPK_ABI_VERSION
        fillerpack.FPK_ABI_VERSION = saved + 1
        try:
            with self.assertRaises(fillerpack.FillerpackLibraryError) as cm:
                fillerpack._Lib(lib.cdll, lib.path)
            self.assertIn("ABI version %d" % saved, str(cm.exception))
        finally:
            fillerpack.FPK_ABI_VERSION = saved

    def test_every_header_function_is_bound_exactly(self):
        # Each FPK_API declaration of capi/fillerpack.h has its ctypes prototype, with the same types.
        header = os.path.join(HERE, "..", "..", "capi", "fillerpack.h")
        with open(header) as f:
            text = re.sub(r"/\*.*?\*/", " ", f.read(), flags=re.S)
        c = ctypes
        types = {
            "fpk_status": c.c_int32, "int32_t": c.c_int32, "int64_t": c.c_int64, "uint64_t": c.c_uint64,
            "double": c.c_double, "const char*": c.c_char_p, "void*": c.c_void_p, "fpk_sim*": c.c_void_p,
            "const fpk_sim*": c.c_void_p, "fpk_sim**": c.POINTER(c.c_void_p), "int32_t*": c.POINTER(c.c_int32),
            "int64_t*": c.POINTER(c.c_int64), "uint64_t*": c.POINTER(c.c_uint64),
            "double*": c.POINTER(c.c_double), "const double*": c.POINTER(c.c_double),
            "const int32_t*": c.POINTER(c.c_int32), "const int64_t*": c.POINTER(c.c_int64),
            "fpk_progress_fn": fillerpack.PROGRESS_FN, "void": None,
        }

        def ctype(decl, with_name):
            decl = re.sub(r"\s*\*", "*", " ".join(decl.split()))
            if with_name:
                decl = re.sub(r"\s*\b\w+$", "", decl)
            self.assertIn(decl, types)
            return types[decl]

        lib = fillerpack.load_library()
        declared = re.findall(r"FPK_API\s+([^;]*?)\b(fpk_\w+)\s*\(([^)]*)\)\s*;", text)
        self.assertGreater(len(declared), 40)
        self.assertEqual({d[1] for d in declared}, set(fillerpack._PROTOTYPES))
        for ret, name, params in declared:
            params = params.strip()
            argtypes = [] if params == "void" else [ctype(p, True) for p in params.split(",")]
            fn = getattr(lib, name)
            self.assertIs(fn.restype, ctype(ret, False), name)
            self.assertEqual(list(fn.argtypes), argtypes, name)


class TestGolden(unittest.TestCase):
    def test_setup_calls_reproduce_golden_hash(self):
        with Simulation() as sim:
            types, templates = build_hosts(sim)
            self.assertEqual(types, (0, 1))
            self.assertEqual(templates, (0, 1))
            calls = []
            done = sim.run(100, progress=lambda step: calls.append(step) and False, every=10)
            self.assertEqual(done, 100)
            self.assertEqual(calls, list(range(10, 101, 10)))
            self.assertEqual(len(calls), 10)
            self.assertEqual(sim.step, 100)
            self.assertEqual(sim.state_hash_hex, golden_hash())
            self.assertEqual(sim.state_hash, int(golden_hash(), 16))

    def test_scene_file_reproduces_golden_hash(self):
        with Simulation.from_scene(HOSTS_SCENE) as sim:
            self.assertEqual(sim.step, 0)
            self.assertEqual(sim.run(100), 100)
            self.assertEqual(sim.step, 100)
            self.assertEqual(sim.state_hash_hex, golden_hash())

    def test_threads_do_not_change_results(self):
        with hosts() as sim:
            sim.set_threads(2)
            sim.run(40)
            sim.set_threads(1)  # allowed at any time
            sim.run(60)
            self.assertEqual(sim.state_hash_hex, golden_hash())


class TestState(unittest.TestCase):
    def setUp(self):
        self.sim = hosts()
        self.sim.run(20)

    def tearDown(self):
        self.sim.close()

    def check_getters(self):
        sim = self.sim
        self.assertEqual(sim.counts(), (N_CUBES + N_SPHERES, N_CUBES * CUBE_SITES + N_SPHERES))
        n = N_CUBES + N_SPHERES
        volume = sim.volume
        self.assertTrue(math.isfinite(volume) and volume > 0.0)
        side = volume ** (1.0 / 3.0)
        centres = rows(sim.get_centres(), 3)
        self.assertEqual(len(centres), n)
        for r in centres:
            for x in r:
                self.assertTrue(math.isfinite(x))
                self.assertGreaterEqual(x, 0.0)
                self.assertLess(x, side * (1.0 + 1e-12))
        self.assertGreater(len(set(centres)), n - 1)  # bodies at distinct places
        quats = rows(sim.get_orientations(), 4)
        self.assertEqual(len(quats), n)
        for q in quats:
            self.assertAlmostEqual(math.sqrt(sum(v * v for v in q)), 1.0, delta=1e-9)
        momenta = rows(sim.get_momenta(), 3)
        self.assertEqual(len(momenta), n)
        self.assertTrue(all(math.isfinite(v) for r in momenta for v in r))
        self.assertTrue(any(abs(v) > 0.0 for r in momenta for v in r))
        angular = rows(sim.get_angular_momenta(), 3)
        self.assertEqual(len(angular), n)
        self.assertTrue(all(math.isfinite(v) for r in angular for v in r))
        templ = sim.get_body_templates()
        templ = [int(t) for t in templ]
        self.assertEqual(len(templ), n)
        self.assertEqual(sorted(templ), [0] * N_CUBES + [1] * N_SPHERES)
        for t, l in zip(templ, angular):
            if t == 1:  # free spheres do not rotate
                self.assertEqual(l, (0.0, 0.0, 0.0))
        self.assertTrue(any(abs(v) > 0.0 for t, l in zip(templ, angular) if t == 0 for v in l))
        spheres = rows(sim.get_sphere_positions(), 3)
        self.assertEqual(len(spheres), N_CUBES * CUBE_SITES + N_SPHERES)
        k = 0
        for t, centre in zip(templ, centres):  # body order; each body unwrapped around its wrapped centre
            sites = spheres[k:k + (CUBE_SITES if t == 0 else 1)]
            k += len(sites)
            for p in sites:
                d = dist(p, centre)
                if t == 1:
                    self.assertAlmostEqual(d, 0.0, delta=1e-9)
                else:  # 3 x 3 x 3 hollow cube, spacing about sigma = 1: faces at 1, edges at 1.41, corners at 1.73
                    self.assertGreater(d, 0.5)
                    self.assertLess(d, 2.5)
        self.assertEqual(k, len(spheres))
        return centres

    def test_getters_shapes_and_values(self):
        self.check_getters()

    def test_getters_without_numpy(self):
        saved = fillerpack.USE_NUMPY
        fillerpack.USE_NUMPY = False
        try:
            flat = self.sim.get_centres()
            self.assertIsInstance(flat, list)
            self.assertEqual(len(flat), 3 * (N_CUBES + N_SPHERES))
            self.assertIsInstance(self.sim.get_body_templates()[0], int)
            self.check_getters()
        finally:
            fillerpack.USE_NUMPY = saved

    def test_getters_with_numpy(self):
        try:
            import numpy
        except ImportError:
            self.skipTest("numpy not importable")
        saved = fillerpack.USE_NUMPY
        fillerpack.USE_NUMPY = True
        try:
            self.assertEqual(self.sim.get_centres().shape, (N_CUBES + N_SPHERES, 3))
            self.assertEqual(self.sim.get_orientations().shape, (N_CUBES + N_SPHERES, 4))
            self.assertEqual(self.sim.get_sphere_positions().shape, (N_CUBES * CUBE_SITES + N_SPHERES, 3))
            self.assertEqual(self.sim.get_body_templates().dtype, numpy.int32)
            self.check_getters()
        finally:
            fillerpack.USE_NUMPY = saved

    def test_observables(self):
        sim = self.sim
        self.assertEqual(sim.step, 20)
        xi = sim.packing_fraction
        self.assertTrue(0.0 < xi < 1.0, xi)
        self.assertTrue(math.isfinite(sim.pressure_star))
        self.assertTrue(math.isfinite(sim.beta_pressure))
        t_trans, t_rot = sim.temperature
        self.assertTrue(0.0 < t_trans < 10.0, t_trans)
        self.assertTrue(0.0 < t_rot < 10.0, t_rot)  # the cubes rotate
        h = sim.state_hash
        self.assertIsInstance(h, int)
        self.assertTrue(0 <= h < 2 ** 64)
        self.assertEqual(sim.state_hash_hex, "%016x" % h)
        self.assertEqual(len(sim.state_hash_hex), 16)


class TestRun(unittest.TestCase):
    def test_cancel_from_callback(self):
        with hosts() as sim:
            calls = []

            def progress(step):
                calls.append(step)
                return step >= 30

            with self.assertRaises(Cancelled) as cm:
                sim.run(100, progress=progress, every=10)
            self.assertIsInstance(cm.exception, FillerpackError)
            self.assertEqual(cm.exception.status, FPK_CANCELLED)
            self.assertEqual(cm.exception.done, 30)
            self.assertEqual(calls, [10, 20, 30])
            self.assertEqual(sim.step, 30)
            self.assertEqual(sim.run(70), 70)  # consistent state: the run goes on
            self.assertEqual(sim.step, 100)
            self.assertEqual(sim.state_hash_hex, golden_hash())

    def test_exception_in_callback_is_reraised(self):
        class Boom(Exception):
            pass

        boom = Boom("from the callback")
        with hosts() as sim:
            def progress(step):
                if step == 20:
                    raise boom
                return False

            with self.assertRaises(Boom) as cm:
                sim.run(100, progress=progress, every=5)
            self.assertIs(cm.exception, boom)
            self.assertEqual(sim.step, 20)
            # still usable: the rest of the run gives the uninterrupted result
            calls = []
            self.assertEqual(sim.run(80, progress=lambda s: calls.append(s), every=40), 80)
            self.assertEqual(calls, [60, 100])
            self.assertEqual(sim.step, 100)
            self.assertEqual(sim.state_hash_hex, golden_hash())

    def test_close_inside_callback_is_refused(self):
        with hosts() as sim:
            errors = []

            def progress(step):
                try:
                    sim.close()
                except FillerpackStateError as e:
                    errors.append(e)
                return False

            sim.run(10, progress=progress, every=5)
            self.assertEqual(len(errors), 2)
            self.assertEqual(sim.step, 10)

    def test_bad_run_arguments(self):
        with hosts() as sim:
            sim.start()
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.run(-1)
            self.assertIn("steps", cm.exception.message)
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.run(10, progress=lambda s: False, every=0)
            self.assertIn("every", cm.exception.message)
            self.assertEqual(sim.step, 0)


class TestMisuse(unittest.TestCase):
    def test_kappa_nan(self):
        with Simulation() as sim:
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.set_kappa(float("nan"))
            self.assertEqual(cm.exception.status, FPK_ERR_INVALID)
            self.assertIn("kappa", cm.exception.message)
            self.assertIn("kappa", str(cm.exception))
            self.assertIsInstance(cm.exception, ValueError)

    def test_compression_arguments(self):
        with Simulation() as sim:
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.set_compression(fillerpack.COMPRESSION_OFF, 100)
            self.assertIn("'steps'", cm.exception.message)
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.set_compression(7)
            self.assertIn("'mode'", cm.exception.message)
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.set_compression("slowly")
            self.assertIn("mode 'slowly' is not one of auto, off, ramp", cm.exception.message)

    def test_setup_after_start(self):
        with hosts() as sim:
            sim.start()
            with self.assertRaises(FillerpackStateError) as cm:
                sim.set_kappa(1.0)
            self.assertEqual(cm.exception.status, FPK_ERR_STATE)
            self.assertTrue(cm.exception.message)
            with self.assertRaises(FillerpackStateError):
                sim.add_sphere_type("x", 1.0, 1.0, 1.0)
            with self.assertRaises(FillerpackStateError):
                sim.place_on_lattice([1, 1])
            sim.set_threads(2)  # allowed at any time
            sim.run(100)
            self.assertEqual(sim.state_hash_hex, golden_hash())

    def test_state_and_observables_before_start(self):
        # docs/c-api.md: templates are built at start (their sizes depend on the final n and k_B T), so the
        # state and the observables are read after start.
        with hosts() as sim:
            for read in (lambda: sim.step, lambda: sim.state_hash, lambda: sim.temperature, sim.counts,
                         sim.get_centres):
                with self.assertRaises(FillerpackStateError) as cm:
                    read()
                self.assertEqual(cm.exception.status, FPK_ERR_STATE)
                self.assertIn("start", cm.exception.message)
            sim.start()
            self.assertEqual(sim.step, 0)
            self.assertEqual(sim.counts(), (N_CUBES + N_SPHERES, N_CUBES * CUBE_SITES + N_SPHERES))

    def test_integers_are_not_wrapped(self):
        with Simulation() as sim:
            for call, value in ((sim.set_seed, -1), (sim.set_seed, 2 ** 64), (sim.set_exponent, 2 ** 32 + 12),
                                (sim.set_threads, 2 ** 31), (sim.set_exponent, 12.0)):
                with self.assertRaises(FillerpackInvalidError):
                    call(value)
            sim.set_seed(2 ** 64 - 1)
            with self.assertRaises(FillerpackInvalidError) as cm:
                sim.set_exponent(5)  # 6..400
            self.assertEqual(cm.exception.status, FPK_ERR_INVALID)

    def test_truncated_checkpoint(self):
        with tempfile.TemporaryDirectory() as tmp:
            good = os.path.join(tmp, "good.ckpt")
            cut = os.path.join(tmp, "cut.ckpt")
            with hosts() as sim:
                sim.run(10)
                sim.save_checkpoint(good)
            size = os.path.getsize(good)
            self.assertGreater(size, 100)
            with open(good, "rb") as f, open(cut, "wb") as g:
                g.write(f.read(size // 2))
            with self.assertRaises(FillerpackIOError) as cm:
                Simulation.from_checkpoint(cut)
            self.assertEqual(cm.exception.status, FPK_ERR_IO)
            self.assertTrue(cm.exception.message)
            with self.assertRaises(FillerpackIOError):
                Simulation.from_checkpoint(os.path.join(tmp, "missing.ckpt"))
            with self.assertRaises(FillerpackIOError):
                Simulation.from_scene(os.path.join(tmp, "missing.scene"))
            with Simulation.from_checkpoint(good) as back:
                self.assertEqual(back.step, 10)

    def test_closed_simulation(self):
        sim = hosts()
        sim.close()
        sim.close()  # idempotent
        self.assertTrue(sim.closed)
        with self.assertRaises(FillerpackStateError):
            sim.set_kappa(1.0)
        with self.assertRaises(FillerpackStateError):
            sim.run(1)
        with Simulation() as other:
            pass
        self.assertTrue(other.closed)

    def test_bad_bodies(self):
        with Simulation() as sim:
            t = sim.add_sphere_type("a", 1.0, 1.0, 1.0)
            templ = sim.add_sphere_template(t)
            sim.set_box(10.0)
            with self.assertRaises(FillerpackInvalidError):
                sim.add_bodies(templ, [[1.0, 1.0, 1.0], [2.0, 2.0, 2.0]], [[1.0, 0.0, 0.0, 0.0]])
            with self.assertRaises(FillerpackInvalidError):
                sim.add_bodies(templ, [1.0, 1.0])  # not a multiple of 3
            with self.assertRaises(FillerpackError):
                sim.add_bodies(templ + 5, [[1.0, 1.0, 1.0]])  # no such template
            with self.assertRaises(FillerpackError):
                sim.add_sphere_template(7)  # no such type


class TestCheckpoint(unittest.TestCase):
    def test_round_trip(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "step50.ckpt")
            with hosts() as sim:
                sim.run(50)
                self.assertEqual(sim.step, 50)
                sim.save_checkpoint(path)
                self.assertFalse(os.path.exists(path + ".tmp"))
                sim.run(50)
                h100 = sim.state_hash_hex
            self.assertEqual(h100, golden_hash())
            with Simulation.from_checkpoint(path, threads=1) as back:
                self.assertEqual(back.step, 50)
                back.run(50)
                self.assertEqual(back.step, 100)
                self.assertEqual(back.state_hash_hex, h100)


class TestCustomSetup(unittest.TestCase):
    def test_every_setup_call(self):
        with Simulation() as sim:
            a = sim.add_sphere_type("a", 1.0, 1.0, 1.0)
            dimer = sim.add_template([[-0.5, 0.0, 0.0], [0.5, 0.0, 0.0]], [a, a], 2.0 * math.pi / 6.0)
            single = sim.add_sphere_template(a)
            self.assertEqual((dimer, single), (0, 1))
            sim.set_box(10.0)
            sim.add_bodies(dimer, [[2.0, 2.0, 2.0], [6.0, 6.0, 6.0]], [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
            sim.add_bodies(single, [2.0, 6.0, 2.0])  # flat form, identity orientation
            sim.set_exponent(18)
            sim.set_temperature(1.5)
            sim.set_kappa(2.0)
            sim.set_beta_pressure(0.5)
            sim.set_constant_volume()  # the last ensemble call wins
            sim.set_timestep(0.002)
            sim.set_tau_p(3.0)
            sim.set_seed(123)
            sim.set_cutoff("per_pair")
            sim.set_cutoff(fillerpack.CUTOFF_GLOBAL, 2.5)
            sim.set_integrator("fincham")
            sim.set_integrator(fillerpack.INTEGRATOR_NO_SQUISH)
            sim.set_compression("ramp", 500)
            sim.set_compression(fillerpack.COMPRESSION_AUTO)
            sim.set_skin("auto")
            sim.set_skin(fillerpack.SKIN_AUTO)
            sim.set_skin(0.4)
            sim.set_threads(2)
            sim.start()
            self.assertEqual(sim.counts(), (3, 5))
            self.assertEqual(sim.step, 0)
            self.assertAlmostEqual(sim.volume, 1000.0, delta=1e-9)
            centres = rows(sim.get_centres(), 3)
            for got, want in zip(centres, [(2.0, 2.0, 2.0), (6.0, 6.0, 6.0), (2.0, 6.0, 2.0)]):
                self.assertAlmostEqual(dist(got, want), 0.0, delta=1e-9)
            spheres = rows(sim.get_sphere_positions(), 3)
            self.assertEqual(len(spheres), 5)
            for body in range(2):
                p, q = spheres[2 * body], spheres[2 * body + 1]
                self.assertAlmostEqual(dist(p, q), 1.0, delta=1e-9)
                self.assertAlmostEqual(dist(p, centres[body]), 0.5, delta=1e-9)
            self.assertAlmostEqual(dist(spheres[4], centres[2]), 0.0, delta=1e-9)
            sim.run(50)
            self.assertEqual(sim.step, 50)
            self.assertAlmostEqual(sim.volume, 1000.0, delta=1e-9)  # constant volume
            self.assertTrue(all(math.isfinite(v) for r in rows(sim.get_centres(), 3) for v in r))


def blend(form, psd, bodies):
    """tests/data/blend.scene through the setup calls (for the log-normal and 1500 bodies): one glass-bead
    component of a one-type sphere blend, NPT at p* = 1 with per-pair cutoffs."""
    sim = Simulation()
    glass = sim.add_sphere_type("glass", 1.0, 1.0, 1.0)
    bead = sim.add_sphere_template(glass)
    component = sim.add_component("beads", bead, form, psd, volume_fraction=1.0)
    assert component == 0, component
    sim.set_blend(bodies, classes=0, fine_tail=0.005, coarse_tail=0.005, keep_fine_tail=False,
                  start_packing_fraction=0.1)
    sim.set_cutoff("per_pair")
    sim.set_timestep(0.002)
    sim.set_pressure_star(1.0)
    sim.set_seed(11)
    return sim


# Every form, by name and by constant; the table: 4 edges, then 3 percents.
FORMS = [("lognormal", [1.0, 1.35]), (fillerpack.PSD_LOG_NORMAL, (1.0, 1.35)),
         ("rosin_rammler", [1.0, 3.0]), ("power_law", [0.5, 2.0, 1.5]),
         ("quantiles_lognormal", [0.7, 1.0, 1.45]), ("quantiles_rosin_rammler", [0.7, 1.0, 1.45]),
         ("table", [0.5, 0.8, 1.2, 2.0, 20.0, 50.0, 30.0]),
         (fillerpack.PSD_TABLE, ([0.5, 0.8, 1.2, 2.0], [20.0, 50.0, 30.0]))]


class TestBlend(unittest.TestCase):
    def check_sample(self, sim, bodies):
        """Every body is in a class, the given shares sum to 1 and the sample is close to the distribution (the
        C host test's bounds: the distance counts a fine tail raised beyond the 0.5 % asked)."""
        classes = sim.component_classes(0)
        self.assertGreaterEqual(len(classes), 3)
        self.assertEqual(len(classes), sim.component_class_count(0))
        for k in classes:
            self.assertIsInstance(k, fillerpack.SizeClass)
            self.assertGreater(k.diameter, 0.0)
            self.assertGreaterEqual(k.share_asked, 0.0)
            self.assertGreaterEqual(k.share_given, 0.0)
            self.assertEqual(k.bodies == 0, k.templ < 0, k)
        diameters = [k.diameter for k in classes]
        self.assertEqual(diameters, sorted(diameters))  # finest first
        self.assertEqual(sum(k.bodies for k in classes), bodies)
        self.assertAlmostEqual(sum(k.share_given for k in classes), 1.0, delta=1e-12)
        sample = sim.component_sample(0)
        fine, coarse, ks, share = sample
        self.assertEqual((fine, coarse, ks, share),
                         (sample.fine_tail, sample.coarse_tail, sample.ks_distance, sample.volume_share))
        self.assertGreaterEqual(fine, 0.005 - 1e-15)
        self.assertGreaterEqual(coarse, 0.0)
        self.assertLess(ks, 0.06)
        self.assertAlmostEqual(share, 1.0, delta=1e-12)
        self.assertEqual(sim.counts()[0], bodies)
        # the class templates are the bodies' templates, in their numbers
        templates = [int(t) for t in sim.get_body_templates()]
        for k in classes:
            if k.bodies:
                self.assertEqual(templates.count(k.templ), k.bodies, k)

    def test_setup_calls_give_the_scene_state(self):
        with blend("lognormal", [1.0, 1.35], 1500) as built, Simulation.from_scene(BLEND_SCENE) as loaded:
            built.run(40)
            self.check_sample(built, 1500)
            self.check_sample(loaded, 1500)
            self.assertEqual((built.component_count(), loaded.component_count()), (1, 1))
            # The same classes; their template indices differ by the reference template the setup calls add
            # (template 0, which gets no bodies), a scene's component line has none.
            self.assertEqual([k[:4] for k in built.component_classes(0)],
                             [k[:4] for k in loaded.component_classes(0)])
            self.assertEqual(built.component_sample(0), loaded.component_sample(0))
            loaded.run(40)
            self.assertEqual(loaded.step, 40)
            self.assertEqual(built.state_hash_hex, loaded.state_hash_hex)

    def test_every_form_samples(self):
        for form, psd in FORMS:
            with self.subTest(form=form), blend(form, psd, 2000) as sim:
                sim.start()
                self.check_sample(sim, 2000)

    def test_mass_fraction(self):
        # Two components by mass: the sample's volume shares follow the densities (equal masses, the denser
        # component a third of the volume).
        with Simulation() as sim:
            glass = sim.add_sphere_type("glass", 1.0, 1.0, 1.0)
            steel = sim.add_sphere_type("steel", 1.0, 1.0, 2.0)
            beads = sim.add_component("beads", sim.add_sphere_template(glass), "lognormal", [1.0, 1.2],
                                      mass_fraction=0.5, density=1.0)
            shot = sim.add_component("shot", sim.add_sphere_template(steel), fillerpack.PSD_LOG_NORMAL, [1.0, 1.2],
                                     mass_fraction=0.5, density=2.0)
            self.assertEqual((beads, shot), (0, 1))
            sim.set_blend(2000)
            sim.set_cutoff("per_pair")
            sim.start()
            shares = [sim.component_sample(c).volume_share for c in (beads, shot)]
            self.assertAlmostEqual(sum(shares), 1.0, delta=1e-12)
            self.assertAlmostEqual(shares[1], 1.0 / 3.0, delta=0.005)  # classes round to whole bodies
            self.assertEqual(sum(k.bodies for c in (beads, shot) for k in sim.component_classes(c)), 2000)

    def expect(self, error, words, call, *args, **kwargs):
        with self.assertRaises(error) as cm:
            call(*args, **kwargs)
        self.assertIs(type(cm.exception), error)
        self.assertIn(words, cm.exception.message)
        self.assertIn(words, str(cm.exception))
        return cm.exception

    def test_misuse_is_named(self):
        Invalid, State = FillerpackInvalidError, FillerpackStateError
        with Simulation() as sim:
            glass = sim.add_sphere_type("glass", 1.0, 1.0, 1.0)
            bead = sim.add_sphere_template(glass)
            add = sim.add_component
            good = [1.0, 1.35]
            # the binding's own checks, before the C call
            self.expect(Invalid, "psd_form 'gaussian' is not one of", add, "x", bead, "gaussian", good, 1.0)
            self.expect(Invalid, "psd has 3 values, but form 0 takes 2", add, "x", bead, "lognormal",
                        [1.0, 1.35, 2.0], 1.0)
            self.expect(Invalid, "psd has 2 values, but form 2 takes 3", add, "x", bead, "power_law", good, 1.0)
            self.expect(Invalid, "2n + 1 values", add, "x", bead, "table", [0.5, 0.8, 1.2, 2.0, 20.0, 80.0], 1.0)
            self.expect(Invalid, "psd must be a sequence", add, "x", bead, "lognormal", 1.0, 1.0)
            self.expect(Invalid, "psd must hold numbers", add, "x", bead, "lognormal", [1.0, None], 1.0)
            self.expect(Invalid, "name must be a str", add, None, bead, "lognormal", good, 1.0)
            self.expect(Invalid, "templ must be an integer", add, "x", 0.0, "lognormal", good, 1.0)
            self.expect(Invalid, "templ = 4294967296 is out of range", add, "x", 2 ** 32, "lognormal", good, 1.0)
            # the library's checks
            self.expect(Invalid, "argument 'psd_form' is 9", add, "x", bead, 9, good, 1.0)
            self.expect(Invalid, "argument 'templ' is 1", add, "x", bead + 1, "lognormal", good, 1.0)
            self.expect(Invalid, "non-finite value at 1", add, "x", bead, "lognormal", [1.0, math.nan], 1.0)
            self.expect(Invalid, "geometric standard deviation", add, "x", bead, "lognormal", [1.0, 0.5], 1.0)
            self.expect(Invalid, "give the amount", add, "x", bead, "lognormal", good, 0.5, 0.5, 2.5)
            self.expect(Invalid, "give the amount", add, "x", bead, "lognormal", good)
            self.expect(Invalid, "argument 'density'", add, "x", bead, "lognormal", good, mass_fraction=0.5)
            self.expect(Invalid, "sum to 90", add, "x", bead, "table", [0.5, 0.8, 1.2, 2.0, 20.0, 50.0, 20.0], 1.0)
            self.expect(Invalid, "d10 < d50 < d90", add, "x", bead, "quantiles_lognormal", [1.0, 0.7, 1.45], 1.0)
            self.expect(Invalid, "argument 'bodies' is 0", sim.set_blend, 0)
            self.expect(Invalid, "tails must be in 0..0.2", sim.set_blend, 100, fine_tail=0.5)
            self.expect(Invalid, "bodies must be an integer", sim.set_blend, 100.0)
            # queries before start
            for query in (sim.component_classes, sim.component_sample, sim.component_class_count):
                self.expect(State, "has not started", query, 0)
            # a blend without components says so at start; a blend is its own start
            sim.set_blend(100)
            self.expect(State, "a blend is its own start", sim.place_on_lattice, [10])
            self.expect(Invalid, "no component was added", sim.start)
        with blend("lognormal", [1.0, 1.35], 1000) as sim:
            sim.start()
            self.expect(Invalid, "argument 'component' is 1", sim.component_classes, 1)
            self.expect(Invalid, "argument 'cls' is 1000", sim.component_class, 0, 1000)
            self.expect(Invalid, "component = -2147483649 is out of range", sim.component_sample, -2 ** 31 - 1)
            self.expect(State, "setup is frozen", sim.add_component, "x", 0, "lognormal", [1.0, 1.35], 1.0)
            self.expect(State, "setup is frozen", sim.set_blend, 100)


if __name__ == "__main__":
    unittest.main()
