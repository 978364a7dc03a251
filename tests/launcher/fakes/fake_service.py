#!/usr/bin/env python3
"""A stand-in tvmpc service for launcher tests: takes the common service options, publishes a
real Diagnostics_ heartbeat at 2 Hz on rt/<robot>/diagnostics (through a child
`tvmpc_probe --publish diagnostics --repeat ... --rate 2`, carrying this process's pid), and
misbehaves on request (never heartbeats, exits after a while, ignores SIGTERM, forks a helper
that must be torn down with it). Prints 'fake <name> pid <pid> helper <pid>' at start so tests
can find the processes."""

import argparse
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..",
                                "deploy", "lib"))
from tvmpc_launch import probe  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--config")
    parser.add_argument("--robot", default="mc")
    parser.add_argument("--domain", type=int, required=True)
    parser.add_argument("--name", required=True, help="service name in the heartbeat")
    parser.add_argument("--silent", action="store_true", help="never send a heartbeat")
    parser.add_argument("--exit-after", type=float, help="exit after this many seconds")
    parser.add_argument("--exit-code", type=int, default=0)
    parser.add_argument("--ignore-sigterm", action="store_true")
    parser.add_argument("--helper", action="store_true",
                        help="fork a long-lived helper process (same process group)")
    parser.add_argument("--heartbeat-for", type=float,
                        help="stop heartbeating (but keep running) after this many seconds")
    parser.add_argument("--output", help="recorder stand-in: write a line to this file")
    parser.add_argument("--scenario", help="commander stand-in: print this file's first line")
    parser.add_argument("--summary", help="commander stand-in: write a JSON summary here on exit")
    args = parser.parse_args()

    if args.ignore_sigterm:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    else:
        signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    helper = subprocess.Popen(["sleep", "600"]) if args.helper else None
    print(f"fake {args.name} pid {os.getpid()} helper {helper.pid if helper else 0}", flush=True)
    if args.config:
        print(f"config {args.config}", flush=True)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as stream:
            stream.write(f"recorded by {args.name} on domain {args.domain}\n")
    if args.scenario:
        with open(args.scenario, encoding="utf-8") as stream:
            print(f"scenario {stream.readline().strip()}", flush=True)

    publisher = None
    if not args.silent:
        sample = {"service_name": args.name, "lifecycle_state": 2, "pid": os.getpid()}
        build_dir = os.environ.get("TVMPC_BUILD_DIR", "build")
        publisher = subprocess.Popen([
            probe.probe_path(build_dir), "--domain", str(args.domain), "--robot", args.robot,
            "--publish", "diagnostics", "--json", json.dumps(sample), "--repeat", "1000000",
            "--rate", "2", "--wait-readers", "0"])
    try:
        started = time.monotonic()
        while args.exit_after is None or time.monotonic() - started < args.exit_after:
            if (publisher is not None and args.heartbeat_for is not None
                    and time.monotonic() - started >= args.heartbeat_for):
                print(f"fake {args.name} stops heartbeating", flush=True)
                publisher.kill()
                publisher.wait()
                publisher = None
            if publisher is not None and publisher.poll() is not None:
                # e.g. the group's SIGTERM at teardown: keep running (a --ignore-sigterm
                # process must still be there for the SIGKILL), just without heartbeats.
                print(f"heartbeat publisher exited with code {publisher.returncode}",
                      file=sys.stderr, flush=True)
                publisher = None
            time.sleep(0.1)
        print(f"fake {args.name} exiting with code {args.exit_code}", flush=True)
        if args.summary:
            with open(args.summary, "w", encoding="utf-8") as stream:
                json.dump({"written_by": args.name, "exit_code": args.exit_code}, stream)
        return args.exit_code
    finally:
        if publisher is not None and publisher.poll() is None:
            publisher.kill()
            publisher.wait()


if __name__ == "__main__":
    sys.exit(main())
