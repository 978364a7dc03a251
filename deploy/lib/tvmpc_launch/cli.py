"""Command line of `deploy/launch` (see `deploy/launch --help` and docs/usage.md)."""

import argparse
import os
import subprocess
import sys

from tvmpc_launch import composition as comp
from tvmpc_launch import domains, probe, supervisor, terrain_check
from tvmpc_launch.strict_yaml import FileError

EXIT_USAGE = 2

_EPILOG = """\
composition file (every key is described in docs/usage.md):
  name, description, robot (default mc), dds_profile (default configs/dds/loopback.xml, null for
  none), domain (auto | 0..230), time_mode (realtime | lockstep), stop_grace_s,
  heartbeat_timeout_s (default for processes), processes: list of
    name, executable (relative to the build dir), config (relative to the repo), args,
    lockstep_args, env, common_args, after, ready (heartbeat | none), service,
    heartbeat_timeout_s, liveness_timeout_s, restart (never | on-failure:N), required, terminal,
    record_arg, scenario_arg, summary_arg
  Placeholders in executable/config/args/env: {repo} {build_dir} {domain} {robot} {time_mode}
  {record} {scenario} {summary}.

what the launcher does:
  validates the whole file (any problem: one line 'deploy/launch: error: FILE:LINE: KEY: ...',
  exit 2); exports CYCLONEDDS_URI, TVMPC_DOMAIN, TVMPC_ROBOT, TVMPC_TIME_MODE; starts the
  processes in order (each in its own process group, killed if the launcher dies), appending
  '--config FILE --robot NAME --domain N'; waits for each 'ready: heartbeat' process's
  Diagnostics_ on rt/<robot>/diagnostics; forwards output as '[name] line'; applies restart and
  stop policies; on the end of the run, Ctrl-C, SIGTERM or a failure sends SIGTERM to every
  process group, then SIGKILL after stop_grace_s.

exit codes:
  0 success; 1 a process failed or did not come up; 2 bad command line or composition;
  124 --timeout reached; 128+N stopped by signal N (130 Ctrl-C, 143 SIGTERM); a terminal
  process's own exit code when it fails.
"""


def repo_root():
    return os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def _parser(repo):
    names = ", ".join(comp.list_compositions(repo)) or "none yet"
    parser = argparse.ArgumentParser(
        prog="deploy/launch",
        description="Start a tvmpc composition (a set of processes on one DDS domain), watch it, "
                    "and tear it down.",
        epilog=_EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("composition",
                        help=f"a name in deploy/compositions/ ({names}) or a path to a YAML file")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario file, passed to the process with scenario_arg")
    parser.add_argument("--lockstep", action="store_true",
                        help="run in lockstep time mode (adds each process's lockstep_args and "
                             "exports TVMPC_TIME_MODE=lockstep)")
    parser.add_argument("--domain", type=int, metavar="N",
                        help="DDS domain id 0..230 (default: the composition's, else a free one "
                             f"in {domains.DOMAIN_MIN}..{domains.DOMAIN_MAX})")
    parser.add_argument("--record", metavar="PATH",
                        help="start the recorder (the process with record_arg) writing to PATH")
    parser.add_argument("--summary", metavar="PATH",
                        help="run summary JSON: passed to the process with summary_arg, else the "
                             "launcher writes its own (processes, exit codes, restarts, "
                             "duration)")
    parser.add_argument("--build-dir", metavar="DIR",
                        help="build tree holding the executables (default: $TVMPC_BUILD_DIR, "
                             "else <repo>/build)")
    parser.add_argument("--timeout", type=float, metavar="S",
                        help="fail (exit 124) if the run lasts longer than S seconds")
    parser.add_argument("--duration", type=float, metavar="S",
                        help="stop successfully S seconds after every process is up")
    parser.add_argument("--check", action="store_true",
                        help="only validate the composition and print the command lines")
    parser.add_argument("--set", action="append", default=[], metavar="PROCESS:KEY.PATH=VALUE",
                        help="override one key of a process's config file (repeatable; after the "
                             "composition's own `set:`; VALUE is YAML, checked by the process like "
                             "the file's value), e.g. mpc_planner:horizon=16")
    return parser


def parse_sets(texts):
    """["process:key.path=value", ...] -> (("process", "key.path=value"), ...); ValueError naming a bad one."""
    pairs = []
    for text in texts:
        process, colon, rest = text.partition(":")
        key, equals, _ = rest.partition("=")
        if not colon or not process or not equals or not key:
            raise ValueError(f"--set {text!r}: expected PROCESS:KEY.PATH=VALUE")
        pairs.append((process, rest))
    return tuple(pairs)


def check_configs(plans, dds_uri):
    """Runs every process that has a config file (a tvmpc executable: `config:` and common_args) with
    --check-config, which loads its config, --set overrides, scenario and terrain files and exits. Returns the
    first failure as one line naming the process, or None."""
    for plan in plans:
        if plan.spec.config is None or not plan.spec.common_args:
            continue
        env = dict(os.environ)
        env.update(plan.env)
        if dds_uri:
            env["CYCLONEDDS_URI"] = dds_uri
        try:
            result = subprocess.run(plan.argv + ["--check-config"], capture_output=True, text=True, env=env,
                                    timeout=60, check=False)
        except (OSError, subprocess.TimeoutExpired) as error:
            return f"{plan.spec.name}: --check-config did not finish: {error}"
        if result.returncode != 0:
            lines = [l for l in (result.stderr + result.stdout).splitlines() if l.strip()]
            return f"{plan.spec.name}: {lines[-1] if lines else f'exit status {result.returncode}'}"
    return None


def _usage_error(text):
    print(f"deploy/launch: error: {text}", file=sys.stderr)
    return EXIT_USAGE


def main(argv=None):
    repo = repo_root()
    args = _parser(repo).parse_args(argv)
    build_dir = os.path.abspath(args.build_dir or os.environ.get("TVMPC_BUILD_DIR")
                                or os.path.join(repo, "build"))
    if args.domain is not None and not 0 <= args.domain <= 230:
        return _usage_error(f"--domain: expected 0..230, got {args.domain}")
    for option in ("timeout", "duration"):
        value = getattr(args, option)
        if value is not None and value <= 0:
            return _usage_error(f"--{option}: expected a positive number of seconds, got {value:g}")
    if args.scenario and not os.path.isfile(args.scenario):
        return _usage_error(f"--scenario: no such file: {args.scenario}")
    if not os.path.isdir(build_dir):
        return _usage_error(f"--build-dir: no such directory: {build_dir}")
    try:
        sets = parse_sets(args.set)
    except ValueError as error:
        return _usage_error(str(error))

    path = comp.find_composition(args.composition, repo)
    lease = None
    try:
        composition = comp.load_composition(path)
        domain = args.domain if args.domain is not None else composition.domain
        if domain is None:
            lease = domains.lease_domain()
            domain = lease.domain
        options = comp.RunOptions(repo=repo, build_dir=build_dir, domain=domain,
                                  lockstep=args.lockstep, record=args.record,
                                  scenario=args.scenario, summary=args.summary, sets=sets)
        plans = comp.plan_run(composition, options)
        terrain_check.check(plans)
        dds_uri = comp.dds_profile_uri(composition, repo)
        if any(p.spec.ready == "heartbeat" for p in plans):
            probe_exe = probe.probe_path(build_dir)
            if not os.access(probe_exe, os.X_OK):
                raise FileError(path, 0, "processes", f"'ready: heartbeat' needs the probe "
                                f"{probe_exe} (build target tvmpc_probe, or set TVMPC_PROBE)")
    except FileError as error:
        return _usage_error(str(error))
    except RuntimeError as error:
        return _usage_error(str(error))

    time_mode = "lockstep" if args.lockstep else composition.time_mode
    if args.check:
        print(f"composition '{composition.name}': {len(plans)} processes, domain {domain}, "
              f"{time_mode}")
        for plan in plans:
            print("  " + " ".join(plan.argv))
        problem = check_configs(plans, dds_uri)
        if problem:
            return _usage_error(problem)
        return 0

    env = dict(os.environ)
    env.update({"TVMPC_DOMAIN": str(domain), "TVMPC_ROBOT": composition.robot,
                "TVMPC_TIME_MODE": time_mode, "TVMPC_BUILD_DIR": build_dir,
                "PYTHONUNBUFFERED": "1"})
    if dds_uri is not None:
        env["CYCLONEDDS_URI"] = dds_uri
    owns_summary = any(p.spec.summary_arg for p in plans)
    settings = supervisor.Settings(
        build_dir=build_dir, domain=domain, robot=composition.robot, time_mode=time_mode,
        env=env, stop_grace_s=composition.stop_grace_s, duration_s=args.duration,
        timeout_s=args.timeout, summary_path=None if owns_summary else args.summary)
    try:
        return supervisor.Supervisor(composition, plans, settings).run()
    finally:
        if lease is not None:
            lease.release()
