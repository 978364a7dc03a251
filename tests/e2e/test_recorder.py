#!/usr/bin/env python3
"""tvmpc_recorder as a process: samples published by tvmpc_probe land in the log one line each,
with the exact field values; --replay republishes them so that a subscriber receives the same
samples again. Every process is stopped at the end, also on failure."""

import json
import os
import signal
import subprocess
import sys
import tempfile
import unittest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "deploy", "lib"))
from tvmpc_launch import domains  # noqa: E402

BUILD = os.environ.get("TVMPC_BUILD_DIR") or os.path.join(REPO, "build")
RECORDER = os.path.join(BUILD, "services", "recorder", "tvmpc_recorder")
PROBE = os.environ.get("TVMPC_PROBE") or os.path.join(BUILD, "services", "probe", "tvmpc_probe")
ENV = dict(os.environ, CYCLONEDDS_URI="file://" + os.path.join(REPO, "configs", "dds", "loopback.xml"))
COUNT = 20


class Recorder(unittest.TestCase):
    def setUp(self):
        self.lease = domains.lease_domain(self.id())
        self.domain = str(self.lease.domain)
        self.procs = []
        self.dir = tempfile.mkdtemp(prefix="tvmpc-recorder-test-")

    def tearDown(self):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
            p.wait(10)
            for stream in (p.stdout, p.stderr):
                if stream is not None:
                    stream.close()
        self.lease.release()

    def start(self, argv, **kwargs):
        p = subprocess.Popen(argv, env=ENV, **kwargs)
        self.procs.append(p)
        return p

    def wait_for_heartbeat(self, service):
        probe = subprocess.run([PROBE, "--domain", self.domain, "--topic", "diagnostics", "--json", "--count", "1",
                                "--timeout", "15"], env=ENV, capture_output=True, text=True, timeout=30, check=False)
        self.assertEqual(probe.returncode, 0, f"no heartbeat from {service}: {probe.stderr}")

    def test_record_then_replay(self):
        log = os.path.join(self.dir, "log.jsonl")
        recorder = self.start([RECORDER, "--domain", self.domain, "--output", log, "--topics", "sim_control,diagnostics"],
                              stderr=subprocess.PIPE, text=True)
        self.wait_for_heartbeat("recorder")
        sample = {"tick": 42, "command": 4, "push_force": [1.5, -2.25, 0.1], "duration_s": 0.125}
        pub = subprocess.run([PROBE, "--domain", self.domain, "--publish", "sim_control", "--json", json.dumps(sample),
                              "--repeat", str(COUNT), "--rate", "50", "--wait-readers", "1", "--timeout", "10"],
                             env=ENV, capture_output=True, text=True, timeout=40, check=False)
        self.assertEqual(pub.returncode, 0, pub.stderr)
        recorder.send_signal(signal.SIGTERM)
        self.assertEqual(recorder.wait(15), 0, recorder.stderr.read())

        with open(log, encoding="utf-8") as f:
            header = json.loads(f.readline())
            records = [json.loads(line) for line in f]
        self.assertEqual(header["format"], "tvmpc-log")
        self.assertEqual(header["topics"], ["sim_control", "diagnostics"])
        controls = [r for r in records if r["topic"] == "sim_control"]
        self.assertEqual(len(controls), COUNT)
        for r in controls:
            for key, value in sample.items():
                self.assertEqual(r["data"][key], value)
        times = [r["t"] for r in controls]
        self.assertEqual(times, sorted(times))
        self.assertGreater(times[-1] - times[0], 0.5 * (COUNT - 1) / 50)  # spaced as published (50 Hz)
        sys.stderr.write(f"recorded {len(records)} lines, {len(controls)} sim_control over "
                         f"{times[-1] - times[0]:.3f} s\n")

        listener = self.start([PROBE, "--domain", self.domain, "--topic", "sim_control", "--json", "--count",
                               str(COUNT), "--timeout", "20"], stdout=subprocess.PIPE, text=True)
        replay = subprocess.run([RECORDER, "--domain", self.domain, "--replay", log, "--rate", "4", "--topics",
                                 "sim_control"], env=ENV, capture_output=True, text=True, timeout=40, check=False)
        self.assertEqual(replay.returncode, 0, replay.stderr)
        out, _ = listener.communicate(timeout=30)
        received = [json.loads(line) for line in out.splitlines() if line.strip()]
        self.assertEqual(len(received), COUNT)
        for r in received:
            for key, value in sample.items():
                self.assertEqual(r[key], value)


if __name__ == "__main__":
    unittest.main(verbosity=2)
