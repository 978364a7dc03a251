#!/usr/bin/env python3
"""Bad composition files and bad command lines: each gives exactly one error line on stderr,
naming the file, the line and the key, and exit code 2, before any process is started."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LAUNCH = os.path.join(REPO, "deploy", "launch")

# A valid composition that needs neither DDS nor a build: the base every bad case edits.
GOOD = """\
name: good
description: validation test base
dds_profile: null
processes:
  - name: first
    executable: /bin/sleep
    args: ["30"]
    common_args: false
    ready: none
  - name: second
    executable: /bin/true
    common_args: false
    ready: none
    restart: on-failure:2
    after: first
"""


class CompositionValidation(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)

    def launch(self, text, *args):
        path = os.path.join(self.folder.name, "composition.yaml")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(textwrap.dedent(text))
        result = subprocess.run([sys.executable, LAUNCH, path, "--build-dir", self.folder.name,
                                 "--domain", "7", "--check", *args],
                                capture_output=True, text=True, timeout=30, check=False)
        return path, result

    def assert_one_error(self, text, line, *fragments, args=()):
        path, result = self.launch(text, *args)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [l for l in result.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"expected one error line, got: {result.stderr!r}")
        where = f"{path}:{line}:" if line else f"{path}:"
        self.assertTrue(lines[0].startswith(f"deploy/launch: error: {where}"), lines[0])
        for fragment in fragments:
            self.assertIn(fragment, lines[0])
        self.assertEqual(result.stdout, "")
        return lines[0]

    def test_good_file_passes(self):
        _, result = self.launch(GOOD)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("/bin/sleep 30", result.stdout)

    def test_yaml_syntax_error(self):
        self.assert_one_error(GOOD.replace('args: ["30"]', 'args: ["30"'), 8, "YAML syntax error")

    def test_duplicate_key(self):
        self.assert_one_error(GOOD.replace("    ready: none\n  - name: second",
                                           "    ready: none\n    ready: none\n  - name: second"),
                              10, "duplicate key 'ready'")

    def test_unknown_top_level_key(self):
        self.assert_one_error(GOOD + "restart_everything: true\n", 16,
                              "restart_everything:", "unknown key")

    def test_unknown_process_key(self):
        self.assert_one_error(GOOD.replace("    after: first", "    afterr: first"), 15,
                              "processes[1].afterr", "unknown key 'afterr'")

    def test_missing_executable(self):
        self.assert_one_error(GOOD.replace("/bin/true", "services/nope/tvmpc_nope"), 11,
                              "process 'second'.executable", "executable not found",
                              "services/nope/tvmpc_nope")

    def test_bad_restart_policy(self):
        self.assert_one_error(GOOD.replace("on-failure:2", "always"), 14,
                              "processes[1].restart", "'never' or 'on-failure:N'", "'always'")
        self.assert_one_error(GOOD.replace("on-failure:2", "on-failure:0"), 14,
                              "processes[1].restart")

    def test_bad_types(self):
        self.assert_one_error(GOOD.replace("    ready: none\n  - name: second",
                                           "    ready: none\n    required: maybe\n"
                                           "  - name: second"),
                              10, "processes[0].required", "expected true or false")
        self.assert_one_error(GOOD.replace("ready: none\n    restart",
                                           "ready: sometimes\n    restart"),
                              13, "processes[1].ready", "'heartbeat', 'none'")
        self.assert_one_error(GOOD.replace("dds_profile: null", "domain: 999"), 3, "domain",
                              "0..230")
        self.assert_one_error(GOOD + "stop_grace_s: soon\n", 16, "stop_grace_s",
                              "expected a number")

    def test_realtime_settings_become_the_shared_flags(self):
        # /bin/echo stands in for a tvmpc executable: --check prints the planned command line.
        text = GOOD.replace("    executable: /bin/true\n    common_args: false\n",
                            "    executable: /bin/echo\n"
                            "    realtime: {priority: 80, cpus: [1], lock_memory: true}\n")
        _, result = self.launch(text)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("--domain 7 --rt-priority 80 --cpus 1 --lock-memory", result.stdout)
        self.assert_one_error(text.replace("priority: 80", "priority: 100"), 12,
                              "processes[1].realtime.priority", "<= 99")
        self.assert_one_error(text.replace("cpus: [1]", "cpus: [1, 1]"), 12,
                              "processes[1].realtime.cpus", "distinct CPU numbers")
        self.assert_one_error(text.replace("lock_memory: true", "lock: true"), 12,
                              "processes[1].realtime.lock", "unknown key")
        self.assert_one_error(GOOD.replace("    common_args: false\n    ready: none\n    restart",
                                           "    common_args: false\n    realtime: {priority: 10}\n"
                                           "    ready: none\n    restart"),
                              13, "processes[1].realtime", "common_args: true")

    def test_set_maps_and_set_options_become_set_flags(self):
        # /bin/echo stands in for a tvmpc executable: --check prints the planned command line.
        config = os.path.join(self.folder.name, "cfg.yaml")
        with open(config, "w", encoding="utf-8") as stream:
            stream.write("horizon: 10\n")
        text = GOOD.replace("    executable: /bin/true\n    common_args: false\n",
                            "    executable: /bin/echo\n"
                            f"    config: {config}\n"
                            "    set: {horizon: 16, tv_mpc.qp_solver: riccati_ipm, velocity: [0.5, 0, 0]}\n")
        _, result = self.launch(text, "--set", "second:horizon=20")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(f"--config {config} --robot mc --domain 7 --set horizon=16 "
                      '--set tv_mpc.qp_solver="riccati_ipm" --set velocity=[0.5, 0, 0] --set horizon=20',
                      result.stdout)
        self.assert_one_error(text.replace("horizon: 16", "horizon: {a: 1}"), 13, "processes[1].set",
                              "got a mapping")
        self.assert_one_error(text.replace("horizon: 16", "2horizon: 16"), 13, "processes[1].set",
                              "not a config key path")
        self.assert_one_error(text.replace(f"    config: {config}\n", ""), 12, "processes[1].set",
                              "needs 'config:'")
        self.assert_one_error(text, 0, "--set third:", "no process named 'third'",
                              args=["--set", "third:horizon=1"])
        self.assert_one_error(text, 0, "--set first:", "no config file",
                              args=["--set", "first:horizon=1"])
        _, result = self.launch(text, "--set", "second-horizon")
        self.assertEqual(result.returncode, 2)
        self.assertIn("expected PROCESS:KEY.PATH=VALUE", result.stderr)

    def test_missing_required_key(self):
        self.assert_one_error(GOOD.replace("    executable: /bin/true\n", ""), 10,
                              "processes[1]", "missing required key 'executable'")

    def test_bad_references(self):
        self.assert_one_error(GOOD.replace("after: first", "after: third"), 15,
                              "processes[1].after", "unknown process 'third'")
        self.assert_one_error(GOOD.replace("    ready: none\n  - name: second",
                                           "    ready: none\n    after: second\n"
                                           "  - name: second"),
                              5, "cycle")
        self.assert_one_error(GOOD.replace("name: second", "name: first"), 10,
                              "duplicate process name 'first'")

    def test_unknown_placeholder(self):
        self.assert_one_error(GOOD.replace('args: ["30"]', 'args: ["{seconds}"]'), 7,
                              "processes[0].args", "unknown placeholder '{seconds}'")

    def test_options_the_file_cannot_honour(self):
        self.assert_one_error(GOOD, 0, "--record", "record_arg", args=["--record", "/tmp/x"])
        scenario = os.path.join(self.folder.name, "scenario.yaml")
        with open(scenario, "w", encoding="utf-8") as stream:
            stream.write("steps: []\n")
        self.assert_one_error(GOOD, 0, "--scenario", "scenario_arg",
                              args=["--scenario", scenario])

    def test_missing_composition(self):
        result = subprocess.run([sys.executable, LAUNCH, "no_such_composition", "--check",
                                 "--build-dir", self.folder.name],
                                capture_output=True, text=True, timeout=30, check=False)
        self.assertEqual(result.returncode, 2)
        lines = [l for l in result.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1)
        self.assertIn("no_such_composition.yaml", lines[0])
        self.assertIn("no such composition file", lines[0])

    def test_every_shipped_composition_is_valid(self):
        folder = os.path.join(REPO, "deploy", "compositions")
        names = [f for f in os.listdir(folder) if f.endswith(".yaml")]
        self.assertIn("sim_idle.yaml", names)
        sys.path.insert(0, os.path.join(REPO, "deploy", "lib"))
        from tvmpc_launch import composition as comp  # structure only: executables may be unbuilt
        for name in names:
            loaded = comp.load_composition(os.path.join(folder, name))
            self.assertTrue(loaded.processes, name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
