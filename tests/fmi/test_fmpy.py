"""railslip's FMU against fmpy, an importer that is not ours (job `fmi` of scripts/test).

The FMU is built with `railslip fmu` and checked against `railslip run`, both from the
build the job made (`cargo build -p railslip -p railslip-fmu`; RAILSLIP_BIN overrides the
CLI, and the FMU binary is taken from beside it):

- fmpy's validator reports no problem;
- fmpy.simulate_fmu runs the paper-240m FMU (256 modes, h = 2.5e-5 s) for N steps and its end
  outputs equal the last row of `railslip run paper-240m --steps N` value for value, and
  its state hash the CLI's;
- mu_s/mu_k set mid-run (parameters, and the CMD_FRICTION inputs as an fmpy input signal)
  change the saturation value from the next step on;
- bad calls (a parameter out of range, a communication step of 1.5 h, doStep after a
  fault) return fmi3Error with a logged reason and nothing crashes.

Run: python3 -m unittest discover -s tests/fmi -v
"""

import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RAILSLIP = os.environ.get("RAILSLIP_BIN", os.path.join(ROOT, "target", "debug", "railslip"))

# Steps of the comparison runs: 0.2 s at 2.5e-5 s, past the first window jump.
N = 8000
H = 2.5e-5
# Communication step of the comparison runs: 20 internal steps (0.5 ms).
COMM = 20 * H

# A curve no wagon takes at 180 km/h: R 20 m without cant. The wheels climb the rails and a
# step stops with a penetration past the physical bound (a fault) within 2 s.
DERAIL_TOML = """name = "derail"
lead_in_m = 17.0
transition_m = 2.0
radius_m = 20.0
cant_mm = 0.0
arc_m = 30.0
speed_kmh = 50.0
modes = 32
"""

WHEEL_SIGNALS = [
    ("normal_force_n", "normal_n"),
    ("fx_n", "fx_n"),
    ("fy_n", "fy_n"),
    ("creep_force_factor", "creep_force_factor"),
    ("saturation_value", "saturation_value"),
    ("slip", "slip"),
]


def wheel_label(i):
    return "w%d%s" % (i // 2 + 1, "l" if i % 2 == 0 else "r")


def railslip(*args):
    out = subprocess.run([RAILSLIP, *args], capture_output=True, text=True)
    if out.returncode != 0:
        raise AssertionError("railslip %s failed: %s" % (" ".join(args), out.stderr))
    return out.stdout


class Fmu(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="railslip-fmpy-")
        cls.fmu = os.path.join(cls.tmp, "paper-240m.fmu")
        railslip("fmu", "--scenario", "paper-240m", "--out", cls.fmu)
        cls.md = read_model_description(cls.fmu)
        cls.vr = {v.name: v.valueReference for v in cls.md.modelVariables}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def slave(self, fmu, md, logs):
        def logger(env, status, category, message):
            logs.append((status, category.decode(), message.decode()))

        s = FMU3Slave(
            guid=md.guid,
            unzipDirectory=extract(fmu, unzipdir=tempfile.mkdtemp(dir=self.tmp)),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="fmpy",
        )
        s.instantiate(loggingOn=False, logMessage=logger)
        return s

    def test_validate_fmu_reports_nothing(self):
        self.assertEqual(validate_fmu(self.fmu), [])

    def test_model_description_has_units_and_dbc_names(self):
        by_name = {v.name: v for v in self.md.modelVariables}
        self.assertEqual(by_name["CONTACT_W1.normal_force_n"].unit, "N")
        self.assertEqual(by_name["CONTACT_W8.fy_n"].unit, "N")
        self.assertEqual(by_name["distance_m"].unit, "m")
        self.assertEqual(by_name["speed_kmh"].unit, "km/h")
        self.assertEqual(by_name["mu_s"].variability, "tunable")
        self.assertEqual(by_name["CMD_FRICTION.mu_k"].causality, "input")
        self.assertEqual(by_name["state_hash_hi"].type, "UInt32")
        self.assertEqual(float(self.md.defaultExperiment.stepSize), H)

    def test_simulate_fmu_equals_railslip_run_value_for_value(self):
        result = simulate_fmu(self.fmu, stop_time=N * H, output_interval=COMM)
        end = result[-1]
        out = os.path.join(self.tmp, "run")
        summary = json.loads(
            railslip("run", "paper-240m", "--steps", str(N), "--out", out, "--quiet", "--json")
        )
        with open(os.path.join(out, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        last = rows[-1]
        self.assertEqual(int(end["step"]), N)
        self.assertEqual(float(last["time_s"]), float(end["time"]))
        self.assertEqual(float(last["distance_m"]), float(end["distance_m"]))
        compared = 0
        for i in range(8):
            for fmi_name, csv_name in WHEEL_SIGNALS:
                fmu_value = float(end["CONTACT_W%d.%s" % (i + 1, fmi_name)])
                cli_value = float(last["%s_%s" % (wheel_label(i), csv_name)])
                self.assertEqual(fmu_value, cli_value, "wheel %d %s" % (i + 1, fmi_name))
                compared += 1
        self.assertEqual(compared, 48)
        fmu_hash = "%08x%08x" % (int(end["state_hash_hi"]), int(end["state_hash_lo"]))
        self.assertEqual(fmu_hash, summary["state_hash"])
        self.assertFalse(bool(end["fault"]))

    def sat_per_normal(self, s):
        names = ["CONTACT_W%d.%s" % (i + 1, q) for i in range(8) for q in ("saturation_value", "normal_force_n")]
        v = s.getFloat64([self.vr[n] for n in names])
        return np.array(v[0::2]) / np.array(v[1::2])

    def test_friction_parameters_change_the_saturation_value_from_the_next_step(self):
        logs = []
        s = self.slave(self.fmu, self.md, logs)
        s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        k = 2000
        s.doStep(0.0, k * H)
        before = self.sat_per_normal(s)
        s.setFloat64([self.vr["mu_s"], self.vr["mu_k"]], [0.2, 0.15])
        # Set, not yet stepped: the outputs are still those of step k.
        np.testing.assert_array_equal(self.sat_per_normal(s), before)
        s.doStep(k * H, H)
        after = self.sat_per_normal(s)
        # saturation value = mu_s N / static load: the ratio to N scales with mu_s alone.
        np.testing.assert_allclose(after / before, 0.2 / 0.3, rtol=1e-12)
        s.terminate()
        s.freeInstance()
        self.assertEqual(logs, [])

    def test_cmd_friction_inputs_through_simulate_fmu_act_from_the_next_step(self):
        t_change = 2000 * H
        signals = np.array(
            [(0.0, 0.3, 0.22), (t_change, 0.3, 0.22), (t_change, 0.2, 0.15), (N * H, 0.2, 0.15)],
            dtype=[("time", np.float64), ("CMD_FRICTION.mu_s", np.float64), ("CMD_FRICTION.mu_k", np.float64)],
        )
        names = ["CONTACT_W1.saturation_value", "CONTACT_W1.normal_force_n"]
        r = simulate_fmu(self.fmu, stop_time=t_change + 4 * H, output_interval=H, input=signals, output=names)
        ratio = r[names[0]] / r[names[1]]
        i = int(np.argmin(np.abs(r["time"] - t_change)))
        self.assertAlmostEqual(float(r["time"][i]), t_change, delta=1e-9)
        # Up to the change point the static coefficient is 0.3, from the next step on 0.2.
        np.testing.assert_allclose(ratio[i + 1 :] / ratio[i], 0.2 / 0.3, rtol=1e-12)
        np.testing.assert_allclose(ratio[1 : i + 1] / ratio[i], 1.0, rtol=1e-12)

    def test_parameter_out_of_range_is_an_error_with_a_log_line(self):
        logs = []
        s = self.slave(self.fmu, self.md, logs)
        with self.assertRaises(Exception):
            s.setFloat64([self.vr["mu_s"]], [5.0])
        self.assertEqual(len(logs), 1, logs)
        self.assertEqual(logs[0][0], 3)
        self.assertIn("mu_s = 5 is outside 0.01..=2", logs[0][2])
        # Refused, so unchanged.
        self.assertEqual(s.getFloat64([self.vr["mu_s"]]), [0.3])
        s.freeInstance()

    def test_communication_step_of_one_and_a_half_h_is_an_error_with_a_log_line(self):
        logs = []
        s = self.slave(self.fmu, self.md, logs)
        s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        with self.assertRaises(Exception):
            s.doStep(0.0, 1.5 * H)
        self.assertEqual(len(logs), 1, logs)
        self.assertIn("not a whole number of internal steps", logs[0][2])
        self.assertEqual(s.getUInt64([self.vr["step"]]), [0])
        # The instance is unchanged and steps on.
        s.doStep(0.0, 2 * H)
        self.assertEqual(s.getUInt64([self.vr["step"]]), [2])
        s.terminate()
        s.freeInstance()

    def test_do_step_after_a_fault_is_an_error_with_a_log_line(self):
        toml = os.path.join(self.tmp, "derail.toml")
        with open(toml, "w") as f:
            f.write(DERAIL_TOML)
        fmu = os.path.join(self.tmp, "derail.fmu")
        railslip("fmu", "--scenario", toml, "--out", fmu)
        md = read_model_description(fmu)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        logs = []
        s = self.slave(fmu, md, logs)
        s.enterInitializationMode(startTime=0.0)
        s.setFloat64([vr["speed_kmh"]], [180.0])
        s.exitInitializationMode()
        t, faulted = 0.0, False
        for k in range(400):
            try:
                s.doStep(k * 100 * H, 100 * H)
            except Exception:
                faulted = True
                break
        self.assertTrue(faulted, "the derailment must fault the plant")
        self.assertEqual(s.getBoolean([vr["fault"]]), [True])
        self.assertIn("the simulation diverged", logs[-1][2])
        with self.assertRaises(Exception):
            s.doStep(s.getFloat64([vr["time"]])[0], 100 * H)
        self.assertIn("fmi3DoStep after a fault", logs[-1][2])
        self.assertTrue(all(status == 3 for status, _, _ in logs), logs)
        # Reset clears the fault and the plant runs again from the start.
        s.reset()
        self.assertEqual(s.getBoolean([vr["fault"]]), [False])
        s.freeInstance()


if __name__ == "__main__":
    unittest.main()
