#!/usr/bin/env python3
"""The Python client against a real aeroeld (issue 6, acceptance item 9): submit, stream,
fetch. Usage: python_client_test.py AEROELD_BINARY CLIENT_DIR (ctest passes both)."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

DAEMON, CLIENT_DIR = sys.argv[1], sys.argv[2]
sys.path.insert(0, CLIENT_DIR)
import aeroel_client  # noqa: E402

# cantilever-gravity with 50 elements: about 1.2 ms per step here, so 1000 steps ~ 1.2 s,
# long enough that the stream is read while the case runs.
SLOW = {"members[0].elements": 50, "time.t_end_s": 1.0, "time.output_every": 4}


class PythonClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="aeroel-pyclient-")
        cls.daemon = subprocess.Popen(
            [DAEMON, "--listen", "127.0.0.1:0", "--db", os.path.join(cls.dir, "aeroel.db"),
             "--token", "py-token"],
            stdout=subprocess.PIPE, text=True)
        line = cls.daemon.stdout.readline()
        cls.url = line.split()[3].rstrip("/")
        cls.client = aeroel_client.Client(cls.url, token="py-token")

    @classmethod
    def tearDownClass(cls):
        cls.daemon.terminate()  # SIGTERM: the daemon must exit 0
        code = cls.daemon.wait(timeout=30)
        shutil.rmtree(cls.dir)
        if code != 0:
            raise RuntimeError(f"aeroeld exited {code} on SIGTERM")

    def test_submit_stream_and_fetch(self):
        case = self.client.submit(preset="cantilever-gravity", overrides=SLOW)
        self.assertEqual(case["status"], "queued")
        steps, statuses, done = [], [], None
        for event in self.client.events(case["id"]):
            if event.name == "sample":
                self.assertEqual(event.id, str(event.data["step"]))
                steps.append(event.data["step"])
            elif event.name == "status":
                statuses.append(event.data["status"])
            elif event.name == "done":
                done = event.data
        self.assertEqual(done["status"], "succeeded")
        self.assertEqual(statuses[-1], "succeeded")
        self.assertEqual(steps, list(range(0, 1001, 4)))  # every sample, in order, no gap
        series = self.client.series(case["id"])
        self.assertEqual([s["step"] for s in series["samples"]], steps)
        self.assertIn("energy_error_J", series["columns"])
        csv = self.client.series(case["id"], csv=True)
        self.assertEqual(len(csv.splitlines()), 1 + len(steps))
        results = self.client.results(case["id"])
        self.assertEqual(results["steps"], 1000)
        self.assertEqual(results["energy"]["final_total_J"], series["samples"][-1]["total_J"])
        self.assertLess(results["energy"]["max_rel_error"], 1e-6)  # ICEC conserves energy

    def test_resumes_after_last_event_id(self):
        case = self.client.submit(preset="free-chain")
        self.client.wait(case["id"], timeout_s=120)
        rest = [e.data["step"] for e in self.client.events(case["id"], last_event_id=150)
                if e.name == "sample"]
        self.assertEqual(rest, list(range(151, 201)))

    def test_errors_carry_the_problem(self):
        with self.assertRaises(aeroel_client.AeroelError) as caught:
            self.client.submit(preset="free-chain", overrides={"time.dt_s": -1})
        self.assertEqual(caught.exception.status, 422)
        self.assertIn("time.dt_s", str(caught.exception))
        with self.assertRaises(aeroel_client.AeroelError) as caught:
            aeroel_client.Client(self.url, token="").cases()
        self.assertEqual(caught.exception.status, 401)

    def test_command_line_submit_wait(self):
        env = dict(os.environ, AEROEL_URL=self.url, AEROELD_TOKEN="py-token")
        run = subprocess.run(
            [sys.executable, os.path.join(CLIENT_DIR, "aeroel_client.py"), "submit", "--preset",
             "free-chain", "--set", "time.t_end_s=2", "--set", "integrator=trapezoidal", "--wait"],
            env=env, capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr)
        case = json.loads(run.stdout)
        self.assertEqual(case["status"], "succeeded")
        summary = self.client.results(case["id"])
        self.assertEqual(summary["integrator"], "trapezoidal")
        self.assertEqual(summary["steps"], 20)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
